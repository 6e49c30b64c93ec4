#pragma once
/// One warehouse run in one process: the real planner and scheduler cores driving SimWorld
/// through in-process links (no ROS master, no sockets), watched by the Monitor.
#include <map_processing/lane_graph.h>
#include <mission_planner/mission.h>
#include <mission_planner/mission_planner.h>
#include <mission_planner/order_stream.h>
#include <mission_planner/planner_params.h>
#include <task_scheduler/scheduler_params.h>
#include <task_scheduler/task_scheduler.h>
#include <warehouse_model/lifelong_metrics.h>
#include <warehouse_model/run_metrics.h>

#include <optional>
#include <string>
#include <vector>

#include "warehousim/sim_params.h"

namespace warehousim
{
struct RunConfig
{
  mission_planner::PlannerParams planner;
  task_scheduler::SchedulerParams scheduler;
  SimParams sim;
  std::size_t vehicles = 0;   ///< 0: one per dock
  double max_time_s = 36000;  ///< virtual time after which an unfinished run stops
  /// Lifelong: truck orders that arrive while the fleet runs (mission_planner order_stream.h), each planned with the
  /// live fleet when its time comes, after the plan's. The run then lasts duration_s, however many are done; without
  /// a duration (a MAPD task stream), until every order that was to come has come and is delivered.
  std::vector<mission_planner::TimedOrder> arrivals;
  double duration_s = 0.0;  ///< > 0: a lifelong run of this length (virtual s)
  double warmup_s = 0.0;    ///< the first seconds of a lifelong run, left out of its rates
};

/// Sets the supervisor and the planner's settings that go with it, as the launch files do: with tpg the planner
/// costs pairs in time and releases a truck's next group once its earlier pallets are picked, with the others in
/// distance and on delivery, as the paper's; it dispatches idle vehicles only.
void selectSupervisor(RunConfig& config, const std::string& supervisor);
/// The scheduler's vehicles as the planner takes them: broken-down ones leave the planner, and what they block is
/// closed to its planning.
void feedVehicles(mission_planner::MissionPlanner& planner, const std::vector<task_scheduler::VehicleReport>& reports);

struct RunResult
{
  warehouse_model::RunMetrics metrics;
  bool complete = false;                   ///< every pallet delivered
  std::vector<std::string> report;         ///< the monitor's findings, and why a run stopped early
  std::vector<std::string> undeliverable;  ///< missions reported not deliverable, with the reason
  std::vector<std::string> broken;         ///< vehicles retired (broken down, or trapped by those), with why
  std::vector<std::string> stranded;       ///< pallets left on broken-down vehicles (their missions were done again)
  /// What the scheduler's resources say of the map: not well-formed (which endpoints), endpoints short of room.
  std::vector<std::string> notes;
  /// Per vehicle: "agv_1 moving_s=.. waiting_s=.. idle_s=.. grants=.. denials=.. longest_wait_s=.. distance_m=.."
  std::vector<std::string> vehicles;
  /// A lifelong run's rates (RunConfig::duration_s > 0). Its metrics then count every pallet delivered, and
  /// complete says whether every order that arrived was done by the end.
  std::optional<warehouse_model::LifelongMetrics> lifelong;
  /// What the control loop cost, in wall seconds per call, for the scale benchmarks (what is decided never depends
  /// on them): the planner's dispatches (assignment); the scheduler's handling of each report, assignment and
  /// poke (scheduling: routing, timed planning, grants); of that, each timed planning (a joint re-plan or a route
  /// planned alone, TaskScheduler::planningCosts) and, per handling, what was not planning (grant: the
  /// supervisor's decisions and the bookkeeping round them).
  std::vector<double> assignment_s, scheduling_s, planning_s, grant_s;
  double wall_s = 0.0;  ///< the whole run
};

/// Runs the orders to completion (or until the monitor sees a deadlock, or max_time_s); a lifelong run (duration_s >
/// 0) for duration_s, taking config.arrivals as they come.
/// @throws std::invalid_argument on invalid parameters
RunResult runBatch(const map_processing::LaneGraph& graph, const mission_planner::MissionPlan& plan,
                   const RunConfig& config);

}  // namespace warehousim
