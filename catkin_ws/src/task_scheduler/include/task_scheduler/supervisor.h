#pragma once
/// The centralised supervisor (paper Section VI): grants each vehicle its next resource only if the state stays
/// safe, so that vehicles never collide and never deadlock.
///
/// Protocol, one vehicle at a time, every call with the caller's time (seconds, never decreasing):
/// 1. addVehicle(): the vehicle is idle at its parking (a resource only it may use; docks are leaves).
/// 2. setRoute(): a mission was assigned or a pallet picked; the path starts where the vehicle is (position()) and
///    ends at its parking. Accepted only if the resulting state is safe; otherwise try another path (k shortest),
///    or keep the current route and try again later. A route from the parking is accepted whenever the others
///    could finish one by one (the vehicle then goes last): always with banker, after a few moves at worst with
///    modified_banker.
/// 3. request(): the vehicle reached the end of what it holds and asks for its next stage. Granted: it holds
///    both stages and drives into the next one. Denied for waiting (Occupied, OppositeDirection, NotFront,
///    Unsafe, Blocked): it stops and joins the waiting list, and need not ask again: it is re-checked, oldest
///    first, when what it waits for is released (room, direction, order) or after every move and route change
///    (safety), and the grants so made are collected by takeGrants().
/// 4. advance(): the vehicle has physically left its previous stage, which is released.
/// Two-phase moves keep a resource held until the vehicle's body has left it; the safety tests judge the state as
/// if every transition had completed, since completing one needs nothing new.
///
/// Never a deadlock: only safe states are entered, and a safe state always has a grantable move (the first one
/// of its completion), which the re-checks find. No starvation: released room goes to the longest-waiting vehicle
/// first; a vehicle denied for safety waits for vehicles ahead of it in a completion order, and routes are finite,
/// so it is granted once they are through (unless the mission layer keeps giving those vehicles new routes).
/// setOnline(false) marks a faulty vehicle: it keeps what it holds, its route, and is a static obstacle. Vehicles
/// that can then not be shown to finish are blocked (Verdict::Blocked, held where they are) until rerouted around
/// it or, once it is back, until they can be shown to finish again; meanwhile idle vehicles get no new routes, so
/// that the others finish and the blocked ones' way clears. Vehicles out of its way carry on.
///
/// Every decision is a function of the state and the event; nothing reads a clock.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/fleet_state.h"
#include "task_scheduler/grant_rule.h"
#include "task_scheduler/resource_model.h"
#include "task_scheduler/safety_test.h"
#include "task_scheduler/scheduler_params.h"
#include "task_scheduler/vehicle_metrics.h"
#include "task_scheduler/verdict.h"

namespace task_scheduler
{
class Supervisor
{
public:
  /// Uses the rule params.supervisor names (a safety test's, or "tpg"). model must outlive the supervisor.
  /// @throws std::invalid_argument if params.supervisor names no rule
  Supervisor(const ResourceModel& model, const SchedulerParams& params);
  /// Uses the given safety test. model must outlive the supervisor.
  /// @throws std::invalid_argument if test is null
  Supervisor(const ResourceModel& model, std::unique_ptr<SafetyTest> test);
  /// Uses the given rule. model must outlive the supervisor. @throws std::invalid_argument if rule is null
  Supervisor(const ResourceModel& model, std::unique_ptr<GrantRule> rule);

  /// Name of the rule in use ("banker", "modified_banker", "lookahead", "tpg").
  std::string safetyTestName() const { return rule_->name(); }
  /// The temporal plan graph of a plan-executing rule (tpg), null for the safety tests.
  const PlanGraph* planGraph() const { return rule_->planGraph(); }

  /// Adds an idle vehicle at its parking node, which becomes its own.
  /// @throws std::invalid_argument if the id exists, the node is unknown, or its resource is another vehicle's
  ///         parking, occupied, or on another vehicle's route
  void addVehicle(const std::string& id, map_processing::NodeId parking, double now);
  /// Whether a vehicle of that id exists.
  bool hasVehicle(const std::string& id) const { return index_.count(id) != 0; }

  /// Gives the vehicle a new route, if the resulting state is safe and the route avoids other vehicles' parkings.
  /// Refused for an offline vehicle, and for an idle one while vehicles are blocked with no vehicle offline.
  /// The path starts at position(id), or any node of the node or cluster resource the vehicle is on, and ends at
  /// the vehicle's parking, or (plans only) at a new place to rest at (mayRest(); refused unless
  /// FleetState::mayRestAt()),
  /// which becomes its parking. A transition in progress is kept.
  /// plan: for rules that execute plans (tpg), the route's stages after the current one with their timing and
  /// planned entry times (null: placed after everything planned).
  /// @return whether the route was accepted (otherwise the old one stays)
  /// @throws std::invalid_argument if the path is malformed, starts elsewhere or ends elsewhere
  bool setRoute(const std::string& id, const map_processing::GraphPath& path, double now,
                const std::vector<PlannedStage>* plan = nullptr);
  /// As above, for a node path (the shortest allowed arc between consecutive nodes).
  bool setRoute(const std::string& id, const std::vector<map_processing::NodeId>& nodes, double now);
  /// Plan-executing rules (tpg): gives several vehicles new routes at once with the plan graph they were planned in
  /// (a joint re-plan, FleetPlanner: each vehicle's chain in graph is its current stage then the route's stages).
  /// Each path starts at position(id); a vehicle on an arc keeps it in front of the path's stages.
  /// @throws std::invalid_argument if a route does not fit where its vehicle is; std::logic_error if graph fails
  ///         its check or the rule has no plans
  void replaceRoutes(const std::vector<std::pair<std::string, map_processing::GraphPath>>& routes, PlanGraph graph,
                     double now);
  /// Whether stages may end where they do as a new rest of v (plans only, a node or cluster, nobody else's home).
  bool mayRest(VehicleIndex v, const std::vector<Stage>& stages) const;
  /// The node a new route must start at: where the vehicle leaves its current stage.
  map_processing::NodeId position(const std::string& id) const;

  /// The vehicle asks for its next stage. Granted: it holds it now (in transition until advance()). A vehicle
  /// already granted by a re-check and not yet told (takeGrants) is answered Granted. Wait verdicts put it on the
  /// waiting list; InTransition, RouteDone and Offline do not.
  Verdict request(const std::string& id, double now);
  /// The vehicle has left the stage it came from, which is released; waiting vehicles are re-checked.
  /// @throws std::logic_error if it was not in transition
  void advance(const std::string& id, double now);
  /// Marks the vehicle offline (a static obstacle keeping what it holds) or back online.
  void setOnline(const std::string& id, bool online, double now);

  /// The vehicle broke down for good (FleetState::retire): offline for ever, an obstacle on what it holds, which no
  /// route may use from now on. Routes of others that do are theirs to replace (until then they are blocked, or
  /// under tpg wait for the order); vehicles that cannot be routed around it are to be retired too.
  void retire(const std::string& id, double now);
  /// Whether the vehicle broke down for good.
  bool retired(const std::string& id) const { return state_.retired(index(id)); }
  /// Vehicles granted by re-checks since the last call, in grant order (each now in transition).
  std::vector<std::string> takeGrants();
  /// Vehicles waiting for the supervisor, longest-waiting first.
  std::vector<std::string> waiting() const;
  /// Why a waiting vehicle was last denied; Verdict::Granted if it is not waiting.
  Verdict waitReason(const std::string& id) const;

  /// Whether the vehicle is at the end of its route.
  bool routeDone(const std::string& id) const { return state_.done(index(id)); }
  /// Whether the vehicle was granted a stage it has not yet fully entered.
  bool inTransition(const std::string& id) const { return state_.inTransition(index(id)); }
  /// The vehicle's time accounting up to now.
  VehicleMetrics metrics(const std::string& id, double now) const;
  /// Broken invariants (invariants.h), vehicles named by index(); empty if none.
  std::vector<std::string> invariantViolations() const;

  /// Index of a vehicle in state(). @throws std::invalid_argument if unknown
  VehicleIndex index(const std::string& id) const;
  /// Id of a vehicle index.
  const std::string& id(VehicleIndex v) const { return ids_.at(v); }
  /// The state decided on.
  const FleetState& state() const { return state_; }
  /// The resources.
  const ResourceModel& model() const { return *model_; }

private:
  struct WaitEntry
  {
    VehicleIndex vehicle = kNoVehicle;
    Verdict reason = Verdict::Unsafe;
    ResourceId on = kNoResource;   ///< room, direction, order: the resource waited for; re-checked when released
    std::uint64_t checked = 0;     ///< moves_ when last decided
    bool obstacles_known = false;  ///< for safety: obstacles holds vehicles one of which must move first
    std::vector<VehicleIndex> obstacles;
  };

  void tick(double now);
  bool applyRoute(VehicleIndex v, const StagedRoute& staged, map_processing::NodeId start, double now,
                  const std::vector<PlannedStage>* plan);
  /// The rule's verdict on v's request (physical check first).
  Verdict decide(VehicleIndex v);
  /// Whether stages end at v's parking.
  bool endsAtParking(VehicleIndex v, const std::vector<Stage>& stages) const;
  void grant(VehicleIndex v, double now);
  void wait(VehicleIndex v, Verdict reason, double now);
  void stopWaiting(VehicleIndex v);
  ResourceId waitedOn(VehicleIndex v, Verdict reason) const;
  void note(WaitEntry& entry, Verdict verdict);
  bool mayHaveChanged(const WaitEntry& entry, ResourceId released) const;
  void invalidateWaits();
  void settleActivity(VehicleIndex v, double now);
  void refreshBlocked();
  /// Re-checks waiting vehicles, oldest first: those a physical release of `released` may unblock and those
  /// denied for safety, or everyone if released is kNoResource.
  void recheck(double now, ResourceId released = kNoResource);

  const ResourceModel* model_;
  std::unique_ptr<GrantRule> rule_;
  FleetState state_;
  std::vector<std::string> ids_;
  std::unordered_map<std::string, VehicleIndex> index_;
  std::vector<std::vector<map_processing::NodeId>> exits_;  ///< per vehicle, per stage of its route
  std::vector<ActivityClock> clocks_;
  std::vector<std::uint64_t> moved_at_;  ///< per vehicle: moves_ at its last grant
  std::uint64_t moves_ = 0;              ///< grants so far
  std::vector<WaitEntry> waiting_;       ///< oldest first
  std::vector<VehicleIndex> granted_;
  bool draining() const { return offline_count_ == 0 && blocked_count_ > 0; }

  std::size_t offline_count_ = 0;
  std::size_t blocked_count_ = 0;  ///< vehicles blocked by faults; while any, recomputed after every change
  bool degraded_ = false;          ///< recompute the blocked vehicles at the next change
  double now_;
  std::vector<char> finishable_;
};

}  // namespace task_scheduler
