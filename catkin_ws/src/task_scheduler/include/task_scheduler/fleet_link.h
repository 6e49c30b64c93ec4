#pragma once
/// The scheduler's GoTo side: the server its vehicles hold their sessions with (goto_protocol), the checks a report
/// must pass before it is taken in, the count of those taken per vehicle, and the TaskScheduler that the inputs go
/// to and whose commands go out through it. ROS-free: the time, the journal and the log are the host's
/// (FleetLinkHost), so that the node (TaskSchedulerRos: ROS time, its journal file) and a test drive the same
/// decisions, and a journal replay takes each input as it was taken live.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "goto_protocol/auth.h"
#include "goto_protocol/server.h"
#include "task_scheduler/planner_sync.h"
#include "task_scheduler/report_clock.h"
#include "task_scheduler/scheduler_journal.h"
#include "task_scheduler/task_scheduler.h"

namespace task_scheduler
{
/// What FleetLink needs of the process that runs it.
class FleetLinkHost
{
public:
  enum class Level
  {
    Info,
    Warning,
    Error,
  };

  virtual ~FleetLinkHost() = default;
  /// s: the time of the input being taken while one is (it is journaled with it, so that its replay decides as it
  /// did), else the time now. A report's time is checked against it.
  virtual double time() const = 0;
  /// Journals an input (its kind, and its fields after its time) and takes it (take()) at the time journaled.
  virtual void takeInput(const std::string& kind, std::vector<std::string> fields,
                         const std::function<void()>& take) = 0;
  /// As takeInput, for a check that runs on every poll (fields: none): journaled only if it did something (check()
  /// returned true, or it sent or published anything, which waits for its record).
  virtual void takeCheck(const std::string& kind, const std::function<bool()>& check) = 0;
  /// Sends a command: send() puts it on the link and returns its seq (0: not sent), which is journaled. In a replay
  /// the command went out before: send() is not called and the seq is the journal's.
  virtual std::uint64_t takeSend(const std::function<std::uint64_t()>& send) = 0;
  virtual void log(Level level, const std::string& text) = 0;
};

class FleetLink : public goto_protocol::GotoServerHandler, public VehicleLink
{
public:
  /// Makes the scheduler (graph, params, listener, may_deliver: TaskScheduler's), with no vehicles yet, and the
  /// GoTo server on params' address and heartbeat and line limits, on port (a restarted node's is its journal's,
  /// not params.port), for the vehicles proving keys derived from fleet_key. The scheduler and the link are made
  /// together: each calls the other. sync: the lock-step revisions, changed when a session starts or ends.
  /// @throws std::invalid_argument on invalid params or report_time_tolerance_s (ReportClock)
  /// @throws std::runtime_error if the server cannot listen
  FleetLink(const map_processing::LaneGraph& graph, const SchedulerParams& params, int port,
            const goto_protocol::GotoKey& fleet_key, double report_time_tolerance_s, SchedulerListener& listener,
            std::function<bool(int)> may_deliver, PlannerSync& sync, FleetLinkHost& host);

  /// The server's network work (steady_now: s on a steady clock, for its heartbeats and timeouts) with the inputs
  /// it brings, then the silence check (TaskScheduler::checkSilence), all on the host's time. Whether the
  /// vehicles' states changed: an input taken, a vehicle retired.
  bool poll(double steady_now);
  /// Takes one of the inputs this class journals (connect, disconnect, arrived, lifted, fault, silence) again, at
  /// the host's time (the record's); false if record is of another kind.
  /// @throws std::runtime_error naming the record if it is not well-formed
  bool replay(const JournalRecord& record);
  /// Every session died with the process that held them (after a replay): the vehicles online then go offline.
  void sessionsLost();

  /// The scheduler's time: the host's, or the latest report time taken if later (a simulator's virtual time may
  /// lead the clock the host has heard).
  double now() const { return std::max(host_.time(), clock_.latest()); }
  /// Reports the vehicle sent that were taken in (vehicle_states' `reports`: a lock-stepped simulator counts on
  /// it meaning taken in).
  std::uint64_t reports(const std::string& vehicle) const;
  TaskScheduler& scheduler() { return scheduler_; }
  const TaskScheduler& scheduler() const { return scheduler_; }
  const goto_protocol::GotoServer& server() const { return server_; }

  // goto_protocol::GotoServerHandler: the vehicles' inputs, journaled through the host, then taken.
  bool knownVehicle(const std::string& vehicle) override;
  void onConnected(const std::string& vehicle, bool resumed) override;
  void onDisconnected(const std::string& vehicle, const std::string& reason) override;
  /// "" if the report is taken in, else why not (checkReport), which the vehicle gets as ERROR.
  std::string onArrived(const std::string& vehicle, const goto_protocol::ArrivedReport& report) override;
  /// As onArrived.
  std::string onLifted(const std::string& vehicle, const goto_protocol::LiftedReport& report) override;
  void onFault(const std::string& vehicle, const goto_protocol::FaultReport& report) override;
  void onNotice(const std::string& peer, const std::string& text) override;
  // VehicleLink: the scheduler's commands, on the server through the host (journaled).
  std::uint64_t sendGoto(const GotoCommand& command) override;
  std::uint64_t sendLift(const std::string& vehicle, bool up) override;

private:
  /// "" if a report for command ref (the lift, or a GOTO) with this time may be taken in, else why not. Checked
  /// before the report is journaled or counted: a bogus one (a GOTO never sent, a clock far off) must not count.
  std::string checkReport(const std::string& vehicle, const std::string& what, std::uint64_t ref, bool lift,
                          double time);
  /// Counts a checked report and takes its time.
  void takeReport(const std::string& vehicle, double time);
  // The inputs: each taken live (journaled first) and in a replay.
  void takeConnected(const std::string& vehicle, bool resumed);
  void takeDisconnected(const std::string& vehicle, const std::string& reason);
  void takeArrived(const std::string& vehicle, const goto_protocol::ArrivedReport& report);
  void takeLifted(const std::string& vehicle, const goto_protocol::LiftedReport& report);
  void takeFault(const std::string& vehicle, const goto_protocol::FaultReport& report);
  /// Whether it retired a vehicle.
  bool checkSilence();
  /// A call into the scheduler that throws (an input it cannot use) is logged, never allowed to stop the host.
  void guarded(const std::string& what, const std::function<void()>& call);

  const map_processing::LaneGraph& graph_;
  PlannerSync& sync_;
  FleetLinkHost& host_;
  ReportClock clock_;                             ///< the reports' times
  std::map<std::string, std::uint64_t> reports_;  ///< per vehicle, reports taken in
  std::uint64_t inputs_taken_ = 0;                ///< for poll: whether the states changed
  TaskScheduler scheduler_;
  goto_protocol::GotoServer server_;  ///< last: it calls this class back until it is destroyed
};

}  // namespace task_scheduler
