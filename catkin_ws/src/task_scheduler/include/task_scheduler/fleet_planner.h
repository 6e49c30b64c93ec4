#pragma once
/// Re-planning several vehicles at once (prioritised planning with a search over priority orders, Bennewitz et
/// al. 2002): their planned visits are taken out of the plan graph, then each is planned in time (TimedPlanner)
/// against the visits already there, one after another; the order that gets the work done earliest (the sum of
/// the times the vehicles finish their work) wins. A plan made earlier is thus not a fixed obstacle for ever: at
/// every re-plan a vehicle that is late or in a dead end may come first. The result is a whole plan graph, checked
/// like any commit (acyclic, nothing after a parked vehicle); the caller installs it or keeps the old one.
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include "task_scheduler/motion_model.h"
#include "task_scheduler/plan_graph.h"
#include "task_scheduler/route_geometry.h"
#include "task_scheduler/timed_planner.h"

namespace task_scheduler
{
/// What one vehicle is to be planned for.
struct PlanRequest
{
  VehicleIndex vehicle = kNoVehicle;
  RouteStart start;
  std::vector<RouteGoal> goals;                   ///< the last is its parking
  std::map<map_processing::NodeId, double> work;  ///< seconds it works at these nodes (lifts)
  int rank = 0;                                   ///< lower first in the first order tried
};

/// One vehicle's plan.
struct PlannedRoute
{
  VehicleIndex vehicle = kNoVehicle;
  map_processing::GraphPath path;     ///< from start.node
  std::vector<StageGeometry> stages;  ///< routeGeometry(path)
  /// The stages to commit: those of path after the one held (on an arc start: all of them).
  std::vector<PlannedStage> planned;
  double done_at = 0.0;  ///< its last work goal done (the parking reached, without work)
};

struct JointPlan
{
  std::vector<PlannedRoute> routes;
  PlanGraph graph;
  double score = 0.0;
  /// Requests that could not be planned even first (FleetPlanner::plan): their vehicles keep their plans.
  std::vector<VehicleIndex> left_out;
};

/// Per resource, the vehicle it is the parking of (FleetState::parkingOwner: a dock, or what a broken-down vehicle
/// holds), kNoVehicle if none.
std::vector<VehicleIndex> parkingOwners(const FleetState& state);
/// What vehicle self must not enter: every resource another vehicle owns (owners as parkingOwners gives them).
std::vector<char> ownedByOthers(const std::vector<VehicleIndex>& owners, VehicleIndex self);

class FleetPlanner
{
public:
  /// orders: priority orders tried (the ranked one, then shuffles); plans_max: most vehicle plans over all orders (0:
  /// no bound; a re-plan of more than plans_max / orders requests tries fewer orders, at least one); seed for the
  /// shuffles.
  FleetPlanner(const MotionModel& motion, const TimedPlanner& planner, std::size_t orders, std::size_t plans_max,
               unsigned seed);

  /// Plans the requests together. owners: per resource, the vehicle it is the parking of (FleetState::parkingOwner;
  /// a vehicle never enters another's: a dock, or where a broken-down vehicle stands). If no order plans everyone, a
  /// request that cannot be planned even first is left out of the result (JointPlan::left_out; its vehicle keeps the
  /// plan it has), possibly all of them (no routes).
  /// @return nullopt if no order planned everyone and nothing could be left out
  std::optional<JointPlan> plan(const PlanGraph& graph, const std::vector<PlanRequest>& requests,
                                const std::vector<VehicleIndex>& owners, double now) const;

  /// The priority orders a re-plan of this many requests tries: orders, fewer where that would make more than
  /// plans_max plans, at least one.
  std::size_t ordersFor(std::size_t requests) const;

  /// The stages of a timed route as they are committed, with their timing and placement.
  PlannedRoute route(const PlanRequest& request, const TimedRoute& timed) const;

private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  /// failed: where in order the request is that could not be planned (kNone: none, or the final check failed).
  std::optional<JointPlan> planInOrder(const PlanGraph& graph, const std::vector<const PlanRequest*>& order,
                                       const std::vector<VehicleIndex>& owners, double now, std::size_t& failed) const;

  const MotionModel& motion_;
  const TimedPlanner& planner_;
  std::size_t orders_;
  std::size_t plans_max_;
  std::uint64_t seed_;
};

}  // namespace task_scheduler
