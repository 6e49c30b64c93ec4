#pragma once
/// The task_scheduler node: assignments in, pallet events and vehicle states out, the GoTo side (FleetLink) polled
/// on a wall timer on ROS time, every input journaled. Callbacks translate and call TaskScheduler and FleetLink.
#include <ros/ros.h>
#include <warehouse_msgs/AssignmentArray.h>
#include <warehouse_msgs/GetMissionRecord.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/WarehouseGraph.h>
#include <warehouse_params/fields.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "goto_protocol/auth.h"
#include "task_scheduler/fleet_link.h"
#include "task_scheduler/planner_sync.h"
#include "task_scheduler/scheduler_journal.h"
#include "task_scheduler/scheduler_params.h"
#include "task_scheduler/task_scheduler.h"

namespace task_scheduler
{
/// Every parameter of the node, loaded in one place.
struct SchedulerNodeParams
{
  SchedulerParams scheduler;
  int vehicles = 0;              ///< agv_1..agv_N at docks 1..N; 0: one per dock
  double poll_rate_hz = 200.0;   ///< GoTo server polling
  double status_period_s = 0.5;  ///< vehicle_states at least this often (wall time)
  /// s a report's time (a simulator's virtual time) may be off the node's ROS time; beyond, or
  /// earlier than the vehicle's previous report, the report is refused with an ERROR
  double report_time_tolerance_s = 600.0;
  /// required: the fleet key file (64 hex digits); the vehicles' keys derive from it (goto_protocol/auth.h).
  /// The launch files create a local one under $ROS_HOME when none is given.
  std::string fleet_key_file;
  goto_protocol::GotoKey fleet_key{};  ///< read from fleet_key_file by loadSchedulerNodeParams
  /// The journal of every input taken (scheduler_journal.h); a node that starts and finds it replays it,
  /// and goes on where the one that died stopped (on its GoTo port). Relative: under the ROS log
  /// directory; the launch files name one per launch ($(anon)), so a new launch starts afresh.
  /// "": none, a restarted node starts the run again.
  std::string journal_file;
};

/// Every parameter of the node once (SchedulerParams's by theirs).
template <typename P, typename Visit, warehouse_params::IsParams<P, SchedulerNodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visitFields(p.scheduler, visit);
  visit("vehicles", p.vehicles);
  visit("poll_rate_hz", p.poll_rate_hz);
  visit("status_period_s", p.status_period_s);
  visit("report_time_tolerance_s", p.report_time_tolerance_s);
  visit("fleet_key_file", p.fleet_key_file);
  visit("journal_file", p.journal_file);
}

/// Reads the SchedulerParams fields (same names) and the node's own from the private node handle, strictly
/// (warehouse_params; ~bound_port, which the node itself sets, is known too), and the fleet key from its file.
/// @throws std::invalid_argument naming the parameter that is invalid (and the file, for the key)
SchedulerNodeParams loadSchedulerNodeParams(const ros::NodeHandle& private_nh);

class TaskSchedulerRos : public SchedulerListener, public FleetLinkHost
{
public:
  TaskSchedulerRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

  // SchedulerListener
  void onPicked(const std::string& vehicle, int mission, double now) override;
  void onDelivered(const std::string& vehicle, int mission, double now) override;
  void onMissionFailed(const std::string& vehicle, int mission, const std::string& reason, double now) override;
  void onStranded(const std::string& vehicle, int mission, const std::string& reason, double now) override;
  // FleetLinkHost: ROS time and the journal (task_scheduler_journal.cpp)
  /// ROS time is the input's while one is taken (journaled with it, so that its replay decides as it did).
  double time() const override { return input_time_ ? *input_time_ : ros::Time::now().toSec(); }
  void takeInput(const std::string& kind, std::vector<std::string> fields, const std::function<void()>& take) override;
  void takeCheck(const std::string& kind, const std::function<bool()>& check) override;
  std::uint64_t takeSend(const std::function<std::uint64_t()>& send) override;
  void log(Level level, const std::string& text) override;

private:
  void onGraph(const warehouse_msgs::WarehouseGraph& message);
  void onAssignments(const warehouse_msgs::AssignmentArray& message);
  /// Assigns the missions of message; whether a poke is due now (its answer completed one).
  bool takeAssignments(const warehouse_msgs::AssignmentArray& message);
  void onMissionStatus(const warehouse_msgs::MissionStatus& message);
  /// For a planner that (re)starts mid-run: the pallet events after req.after and the missions held now.
  bool onMissionRecord(warehouse_msgs::GetMissionRecord::Request& request,
                       warehouse_msgs::GetMissionRecord::Response& response);
  void onPoll(const ros::WallTimerEvent& event);
  /// States go out from the poll loop, after the GoTo commands they imply are on the wire, so a
  /// simulator that sees the states can count on having the commands.
  void publishStates() { states_due_ = true; }
  void sendStates();
  void publishEvent(std::uint8_t kind, const std::string& vehicle, int mission, const std::string& reason);
  /// The scheduler's time (FleetLink::now).
  double now() const { return link_->now(); }
  TaskScheduler& scheduler() { return link_->scheduler(); }

  // The planner's inputs: each taken live (journaled first) and in a replay, with input_time_ set by the caller.
  void takeAssignmentsMessage(const warehouse_msgs::AssignmentArray& message);
  void takeStatus(const warehouse_msgs::MissionStatus& message);
  /// The vehicles, idle at their docks and offline until their sessions start.
  void addFleet();

  // The journal (task_scheduler_journal.cpp).
  /// Opens the journal and starts the run, with the scheduler and its GoTo side: afresh (the first record), or by
  /// replaying the one found.
  void startRun();
  /// Holds the input's ROS time while it is taken.
  struct InputTime
  {
    std::optional<double>& slot;
    ~InputTime() { slot.reset(); }
  };
  /// Journals an input about to be taken (fields after its time) and holds the ROS time it is taken at.
  [[nodiscard]] InputTime journalInput(const std::string& kind, std::vector<std::string> fields);
  /// The fields of an assignments or mission status record (after its time).
  static std::vector<std::string> journalFields(const warehouse_msgs::AssignmentArray& message);
  static std::vector<std::string> journalFields(const warehouse_msgs::MissionStatus& message);
  /// Replays one input record.
  void replayInput(const JournalRecord& record);
  /// The seq a command send got: journaled live, taken from the journal in a replay.
  std::uint64_t journalSent(std::uint64_t seq);

  SchedulerNodeParams params_;
  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::set<int> deliverable_;
  PlannerSync sync_;
  /// Assignments that came before the mission status of the same answer (held until it comes).
  std::deque<warehouse_msgs::AssignmentArray> held_assignments_;
  /// Every pallet event published, in seq order: a planner that restarts gets those it missed.
  std::vector<warehouse_msgs::PalletEvent> events_;
  std::set<int> delivered_;  ///< missions delivered: never assigned again
  bool states_due_ = false;
  ros::WallTime last_states_;
  ros::Subscriber graph_sub_, assignments_sub_, status_sub_;
  ros::Publisher states_pub_, events_pub_;
  ros::Publisher markers_pub_;  ///< routes and grants for rviz
  ros::ServiceServer record_srv_;
  ros::WallTimer poll_timer_;  ///< wall time: under a paused simulated clock the network must go on
  std::unique_ptr<JournalWriter> journal_;
  std::optional<JournalCursor> replay_;  ///< while replaying the journal
  std::optional<double> input_time_;     ///< the ROS time of the input being taken
  /// After a replay, the time of the last input replayed: a process that has not heard /clock yet (0) must not
  /// take its first inputs before the ones the dead process took.
  double input_time_floor_ = 0.0;
  /// While a check (takeCheck) runs: whether it does anything is known only after, so its record (and the
  /// sends and events it made) is written then, and its events published.
  bool deferring_ = false;
  std::vector<JournalRecord> deferred_sends_;
  std::vector<warehouse_msgs::PalletEvent> deferred_events_;
  std::uint64_t unsent_ = 0;  ///< refs handed out in a replay for commands never sent
  /// The scheduler and its GoTo side, once the graph is in; last: its server calls back into the members above.
  std::unique_ptr<FleetLink> link_;
};

}  // namespace task_scheduler
