#pragma once
/// The task_scheduler node: assignments in, the GoTo TCP server out to the vehicles, pallet events
/// and vehicle states out to the rest. Callbacks translate and call TaskScheduler and GotoServer.
#include <ros/ros.h>
#include <warehouse_msgs/AssignmentArray.h>
#include <warehouse_msgs/GetMissionRecord.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "task_scheduler/goto_auth.h"
#include "task_scheduler/goto_server.h"
#include "task_scheduler/planner_sync.h"
#include "task_scheduler/report_clock.h"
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
  /// required: the fleet key file (64 hex digits); the vehicles' keys derive from it (goto_auth.h).
  /// The launch files create a local one under $ROS_HOME when none is given.
  std::string fleet_key_file;
  GotoKey fleet_key{};  ///< read from fleet_key_file by loadSchedulerNodeParams
};

/// Reads the SchedulerParams fields (same names) and the node's own from the private node handle,
/// and the fleet key from its file.
/// @throws std::invalid_argument naming the parameter that is invalid (and the file, for the key)
SchedulerNodeParams loadSchedulerNodeParams(const ros::NodeHandle& private_nh);

class TaskSchedulerRos : public GotoServerHandler, public VehicleLink, public SchedulerListener
{
public:
  TaskSchedulerRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

  // GotoServerHandler
  bool knownVehicle(const std::string& vehicle) override;
  void onConnected(const std::string& vehicle, bool resumed) override;
  void onDisconnected(const std::string& vehicle, const std::string& reason) override;
  std::string onArrived(const std::string& vehicle, const ArrivedReport& report) override;
  std::string onLifted(const std::string& vehicle, const LiftedReport& report) override;
  void onFault(const std::string& vehicle, const FaultReport& report) override;
  void onNotice(const std::string& peer, const std::string& text) override;
  // VehicleLink
  std::uint64_t sendGoto(const GotoCommand& command) override;
  std::uint64_t sendLift(const std::string& vehicle, bool up) override;
  // SchedulerListener
  void onPicked(const std::string& vehicle, int mission, double now) override;
  void onDelivered(const std::string& vehicle, int mission, double now) override;
  void onMissionFailed(const std::string& vehicle, int mission, const std::string& reason, double now) override;
  void onStranded(const std::string& vehicle, int mission, const std::string& reason, double now) override;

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
  /// "" if a report for command ref (the lift, or a GOTO) with this time may be taken in, else why
  /// not. Checked before the report counts: a lock-stepped simulator counts on `reports` meaning
  /// reports taken in, so a bogus one (a GOTO never sent, a clock far off) must not count.
  std::string checkReport(const std::string& vehicle, const std::string& what, std::uint64_t ref, bool lift,
                          double time) const;
  /// Counts a checked report (vehicle_states' `reports`) and takes its time.
  void takeReport(const std::string& vehicle, double time);
  /// A report's own time (a simulator's virtual time) if it is later than the clock we have heard.
  double now() const { return std::max(ros::Time::now().toSec(), clock_.latest()); }

  SchedulerNodeParams params_;
  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::unique_ptr<TaskScheduler> scheduler_;
  std::unique_ptr<GotoServer> server_;
  std::set<int> deliverable_;
  PlannerSync sync_;
  /// Assignments that came before the mission status of the same answer (held until it comes).
  std::deque<warehouse_msgs::AssignmentArray> held_assignments_;
  /// Every pallet event published, in seq order: a planner that restarts gets those it missed.
  std::vector<warehouse_msgs::PalletEvent> events_;
  std::set<int> delivered_;                       ///< missions delivered: never assigned again
  std::map<std::string, std::uint64_t> reports_;  ///< per vehicle, reports taken in
  ReportClock clock_;                             ///< the reports' times
  bool states_due_ = false;
  ros::WallTime last_states_;
  ros::Subscriber graph_sub_, assignments_sub_, status_sub_;
  ros::Publisher states_pub_, events_pub_;
  ros::Publisher markers_pub_;  ///< routes and grants for rviz
  ros::ServiceServer record_srv_;
  ros::WallTimer poll_timer_;  ///< wall time: under a paused simulated clock the network must go on
};

}  // namespace task_scheduler
