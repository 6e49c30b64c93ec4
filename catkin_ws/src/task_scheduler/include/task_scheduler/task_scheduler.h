#pragma once
/// The task scheduler (paper Section VI): routes each assigned mission, drives every vehicle stage by stage
/// under the Supervisor, and turns vehicle reports into pallet events. Event-driven and ROS-free: every call
/// carries the time. Under a safety test a route is the shortest safe one (then longer alternatives); under
/// `tpg` each mission is planned in time as a whole (station, truck, then the dock as a parking the next
/// mission replaces) against the others' committed plans.
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "task_scheduler/fleet_planner.h"
#include "task_scheduler/motion_model.h"
#include "task_scheduler/resource_model.h"
#include "task_scheduler/route_geometry.h"
#include "task_scheduler/scheduler_params.h"
#include "task_scheduler/supervisor.h"
#include "task_scheduler/timed_planner.h"
#include "task_scheduler/vehicle_link.h"

namespace task_scheduler
{
/// A mission as the scheduler needs it.
struct MissionOrder
{
  int id = -1;
  map_processing::NodeId input = map_processing::kNoNode;   ///< loading station
  map_processing::NodeId output = map_processing::kNoNode;  ///< truck
};

/// What the scheduler tells the rest of the system (planner, status).
class SchedulerListener
{
public:
  virtual ~SchedulerListener() = default;
  virtual void onPicked(const std::string& vehicle, int mission, double now) = 0;
  virtual void onDelivered(const std::string& vehicle, int mission, double now) = 0;
  /// The vehicle could not do the mission (a refused lift); it is free again, the mission is not done.
  virtual void onMissionFailed(const std::string& vehicle, int mission, const std::string& reason, double now) = 0;
  /// The vehicle broke down with the mission's pallet on board: the pallet is stranded there (reason says where),
  /// the mission goes back to the planner to be done again with another pallet.
  virtual void onStranded(const std::string& vehicle, int mission, const std::string& reason, double now) = 0;
};

enum class VehiclePhase
{
  Idle,      ///< no mission
  ToPick,    ///< on its way to the loading station
  Picking,   ///< lifting
  Carrying,  ///< loaded, on its way to the truck (or holding the pallet at its parking)
  Dropping,  ///< lowering at the truck
};

/// A vehicle as the status and the planner see it.
struct VehicleReport
{
  std::string id;
  VehiclePhase phase = VehiclePhase::Idle;
  Activity activity = Activity::Idle;
  int mission = -1;
  int next_mission = -1;  ///< the one it takes up after this one, -1: none
  map_processing::NodeId last_node = map_processing::kNoNode;
  bool loaded = false;
  bool broken = false;  ///< broken down for good (retire()): it takes no missions
  std::string fault;    ///< why, if broken
  /// If broken: the lane nodes and arcs of what it holds, which nobody can pass any more.
  std::vector<map_processing::NodeId> blocked_nodes;
  std::vector<map_processing::ArcId> blocked_arcs;
  double distance_m = 0.0;  ///< along the paths of the commands it has reported done
  VehicleMetrics metrics;
  std::vector<map_processing::ArcId> route_arcs;    ///< lane arcs still ahead on its route
  std::vector<map_processing::ArcId> granted_arcs;  ///< of those and the one it is on, the granted ones
};

class TaskScheduler
{
public:
  /// may_deliver: whether the truck may take a mission's pallet now (the loading order).
  /// @throws std::invalid_argument on invalid params
  TaskScheduler(const map_processing::LaneGraph& graph, const SchedulerParams& params, VehicleLink& link,
                SchedulerListener& listener, std::function<bool(int)> may_deliver);

  /// Adds a vehicle idle at its dock.
  void addVehicle(const std::string& id, map_processing::NodeId dock, double now);
  /// A mission for a vehicle: for an idle one (it may still be driving home) its mission, for a busy one the next,
  /// which it takes up at its truck. @throws std::logic_error if it has a next mission already
  void assign(const std::string& id, const MissionOrder& mission, double now);

  /// The vehicle reached the end of the GoTo command ref.
  void onArrived(const std::string& id, std::uint64_t ref, double now);
  /// The vehicle's lift command ref finished (ok) or was refused (reason).
  void onLifted(const std::string& id, std::uint64_t ref, bool ok, const std::string& reason, double now);
  /// Whether onArrived (lift = false) or onLifted (lift = true) would take in a report for command ref:
  /// a GoTo command resp. the lift under way. Reports of anything else (never sent, already
  /// reported) are ignored there; a caller that counts reports asks first. False for unknown ids.
  bool awaitsReport(const std::string& id, std::uint64_t ref, bool lift) const;
  /// The vehicle's link went down (it stops and keeps what it holds) or came back. A vehicle offline for
  /// params.breakdown_timeout_s is retired (checked at every call that carries the time).
  void setOnline(const std::string& id, bool online, double now);
  /// The vehicle broke down for good (a FAULT, or silence past the timeout): it stays an obstacle where it stopped;
  /// its missions go back to the planner (a pallet on board is reported stranded, with where), the others are
  /// routed around it, and vehicles that cannot be (trapped behind it) are retired as well. Its reports are
  /// ignored from now on. Missions others can no longer reach go back to the planner too (it knows the obstacles
  /// from reports()' blocked_nodes and blocked_arcs, and reports what nobody can reach).
  void retire(const std::string& id, const std::string& reason, double now);
  /// Retires vehicles offline for longer than params.breakdown_timeout_s and, with vehicles broken down, those
  /// trapped (params.trapped_timeout_s); poke() does it too. @return whether it retired any
  bool checkSilence(double now);
  /// The vehicle's link started a new session: it dropped every command it had not finished, so the
  /// ones under way are sent again (they lie within what it holds, so this is always safe).
  void resendCommands(const std::string& id, double now);
  /// The vehicle's link is back: a resumed session (it kept its commands) or a new one (resendCommands() first,
  /// then online: what going online sends is for the new session, and must not be sent twice).
  void reconnect(const std::string& id, bool resumed, double now);
  /// Something outside changed (e.g. a truck's loading group advanced, the planner had its say):
  /// retry what waits, and send vehicles that became free and got no new mission home.
  void poke(double now);

  std::vector<VehicleReport> reports(double now) const;

  /// tpg: the wall seconds of each timed planning (a joint re-plan, or a route planned alone), and their sum: what
  /// the fleet's size costs, for the scale benchmarks. Measured on the machine's clock; no decision reads it.
  const std::vector<double>& planningCosts() const { return planning_s_; }
  double planningSeconds() const { return planning_total_s_; }
  /// One line per vehicle with everything the scheduler knows of it: for reports on a stalled run.
  std::vector<std::string> describe() const;
  const Supervisor& supervisor() const { return supervisor_; }
  const ResourceModel& model() const { return model_; }
  /// The resources with their holds, turning rules and endpoints short of room.
  const PhysicalModel& physical() const { return physical_; }
  std::vector<std::string> vehicles() const;
  /// Every vehicle's missions, current then next, with their stations: what a planner that restarts adopts.
  std::vector<std::pair<std::string, MissionOrder>> heldMissions() const;
  /// The vehicle holding the mission (current or next), empty if none does.
  std::string holderOf(int mission) const;

private:
  /// What a vehicle's arrival at the end of a GoTo command means.
  enum class Arrival
  {
    LeftNode,     ///< out of the node's zone on the arc: the node is released (advance)
    AtHold,       ///< at its hold point on the arc: it asks for the next node
    EnteredNode,  ///< on the next node: the arc is released (advance)
    AtNode,       ///< at the next lane node within a node or cluster stage
  };
  struct Expected
  {
    std::uint64_t ref;
    Arrival arrival;
    GotoCommand command;  ///< kept to send again after a new session
  };
  struct Vehicle
  {
    std::string id;
    map_processing::NodeId dock = map_processing::kNoNode;
    std::optional<MissionOrder> mission;
    std::optional<MissionOrder> next_mission;  ///< taken up when the current one is delivered
    VehiclePhase phase = VehiclePhase::Idle;
    bool loaded = false;
    bool want_route = false;
    /// tpg: its route could not be planned; it tries again from this time on, or at the next pick, delivery, new
    /// mission or vehicle coming or going (retryRoutesNow()).
    double route_retry_at = 0.0;
    std::vector<StageGeometry> stages;  ///< the route; stages[i] is the supervisor's stage base + i
    std::size_t base = 0;
    std::vector<Expected> expected;  ///< GoTo commands under way, oldest first
    std::uint64_t lift_ref = 0;      ///< 0: no lift under way
    std::size_t at = 0;              ///< node stages: index in stages[0].nodes where the vehicle is
    double arc_s = 0.0;              ///< arc stages: where along the arc the last command sent leads
    std::size_t slot = 0;            ///< arc stages: its place in the queue when last sent to a hold point
    bool entering = false;           ///< an entry into the next node has been sent
    bool just_freed = false;         ///< delivered and stays put until the next poke(): a new mission may come
    /// Granted its next stage (an arc, or the node stage of an endpoint's spur or of its junction) while
    /// still busy inside its node stage (a station to serve, nodes of a cluster to pass): it holds both
    /// and leaves once done.
    bool exit_pending = false;
    /// The arc by which it reached (or is reaching) its node: routes must not turn back where the model forbids it.
    map_processing::ArcId arrived_by = std::numeric_limits<map_processing::ArcId>::max();
    map_processing::NodeId last_node = map_processing::kNoNode;
    double distance_m = 0.0;
    double heading = 0.0;         ///< rad, at the end of the last command sent
    bool retired = false;         ///< broken down for good
    std::string fault;            ///< why it was retired
    double offline_since = -1.0;  ///< when its link went down, -1: online
    double reported_at = 0.0;     ///< when it last reported progress (an ARRIVED or LIFTED taken in)
  };

  Vehicle& vehicle(const std::string& id);
  std::size_t stageOffset(const Vehicle& v) const;
  const StageGeometry& current(const Vehicle& v) const { return v.stages[stageOffset(v)]; }
  bool stationAction(const Vehicle& v, map_processing::NodeId node) const;
  bool tryRoute(Vehicle& v, double now);
  /// tpg: plans the rest of the mission in time and commits it, with everyone else that can be re-planned.
  bool planRoute(Vehicle& v, double now);
  /// planRoute() without waiting after a failed try.
  bool planRouteNow(Vehicle& v, double now);
  /// Routes that could not be planned are tried again at the next chance (something changed that may let them).
  void retryRoutesNow();
  /// tpg: re-plans every vehicle that can be (FleetPlanner) and installs the plans; whether it did.
  bool replanAll(double now);
  /// tpg: what a vehicle is to be planned for now, if it can be re-planned now (not in transition, not inside a
  /// cluster or driving to its node).
  /// move_on: also for an idle vehicle at its parking (to be sent home from a rest another plan needs).
  bool planRequest(const Vehicle& v, const PlanGraph::Prediction& predicted, double now, PlanRequest& request,
                   bool move_on = false) const;
  /// tpg_rest_at_work: where the request's vehicle may stay after its last work instead of its dock (kNoNode: the
  /// dock). workers: per resource, the index of the one request working there (-1 none, -2 several); self: its own.
  map_processing::NodeId restAt(const PlanRequest& request, const std::vector<int>& workers, int self) const;
  /// Per resource, the index of the one request working there (-1 none, -2 several).
  std::vector<int> workersOf(const std::vector<PlanRequest>& requests) const;
  /// Ends each request at its rest (restAt) where it has one; returns the parking owners the plans must see: the
  /// re-planned vehicles' old rests given up, their new ones taken.
  std::vector<VehicleIndex> chooseRests(std::vector<PlanRequest>& requests) const;
  /// Whether v may rest at the node now: an endpoint at a dead end with a resource of its own (staying there blocks
  /// nobody's way, only its own spur) that the supervisor lets it rest at.
  bool mayRestAtNode(VehicleIndex v, map_processing::NodeId node) const;
  /// The nearest place from `from` that v may rest at and that is not taken (per resource), or its dock if that is
  /// nearer: where a vehicle with no work left parks, and where one moved on from its rest goes.
  map_processing::NodeId nearestRest(VehicleIndex v, map_processing::NodeId from, map_processing::NodeId dock,
                                     const std::vector<char>& taken) const;
  /// Moves on, first, every idle vehicle resting where one of the requests must work; whether any went.
  bool moveOnResting(const std::vector<PlanRequest>& requests, double now);
  /// The goals of the vehicle's missions from its phase on, and its parking.
  void missionGoals(const Vehicle& v, PlanRequest& request) const;
  /// Takes an accepted route's geometry, keeping the rest of a cluster stage the vehicle is inside.
  void adoptRoute(Vehicle& v, std::vector<StageGeometry> stages, const StageGeometry& old);
  /// A refused route leaves the supervisor on the rest of the old one, counted from its current stage.
  void keepRoute(Vehicle& v, std::size_t offset);
  bool routeLeadsTo(const Vehicle& v, map_processing::NodeId node) const;
  void drive(Vehicle& v, double now);
  void startTransition(Vehicle& v, double now);
  void sendExit(Vehicle& v);
  void sendEntry(Vehicle& v);
  map_processing::ArcId arcBetween(map_processing::NodeId a, map_processing::NodeId b) const;
  std::uint64_t sendGoto(Vehicle& v, map_processing::NodeId node, map_processing::Polyline path, bool stop,
                         Arrival arrival);
  void reslotQueues();
  void settle(double now);
  /// Nodes and arcs of resources that are other vehicles' own (docks, broken-down vehicles): never routed through.
  void othersOwn(const Vehicle& v, std::vector<char>& nodes, std::vector<char>& arcs) const;
  /// Whether the path runs through a node or an arc marked in the masks.
  static bool crosses(const map_processing::GraphPath& path, const std::vector<char>& nodes,
                      const std::vector<char>& arcs);
  /// Whether the rest of its route runs through what another vehicle owns (a broken-down one stands there).
  bool routeCrossesOthers(const Vehicle& v) const;
  /// Why the vehicle can no longer work around the broken-down ones (stuck behind one on an arc; at rest, cut off
  /// from its dock), empty if it can.
  std::string trappedReason(const Vehicle& v) const;
  /// Retires one trapped vehicle (with those it traps in turn); whether it did.
  bool retireTrapped(double now);
  /// Retires trapped vehicles, gives back missions others can no longer reach, and sends the others round.
  void afterBreakdown(double now);
  /// Fills report.blocked_nodes and blocked_arcs of a broken-down vehicle.
  void blockedBy(const Vehicle& v, VehicleReport& report) const;

  ArcSpacing spacing_;
  PhysicalModel physical_;
  const ResourceModel& model_;
  const ArcHolds& holds_;
  MotionModel motion_;
  TimedPlanner planner_;
  FleetPlanner fleet_planner_;
  Supervisor supervisor_;
  SchedulerParams params_;
  VehicleLink& link_;
  SchedulerListener& listener_;
  std::function<bool(int)> may_deliver_;
  std::map<std::string, Vehicle> vehicles_;
  bool replan_due_ = false;    ///< tpg: re-plan the fleet at the next settle()
  bool replan_large_ = false;  ///< tpg: the last joint re-plan had more vehicles than tpg_retry_above
  /// tpg: planningCosts(), planningSeconds(); the planning may nest (a re-plan drives vehicles, which plan), counted
  /// once, at the outermost.
  std::vector<double> planning_s_;
  double planning_total_s_ = 0.0;
  int planning_depth_ = 0;
  template <typename Plan>
  bool timedPlanning(Plan&& plan);
  std::size_t retired_ = 0;  ///< vehicles broken down for good
  double retired_at_ = 0.0;  ///< when the last was retired
};

}  // namespace task_scheduler
