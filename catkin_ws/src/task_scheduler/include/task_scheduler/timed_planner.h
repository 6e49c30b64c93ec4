#pragma once
/// Planning in time (prioritised planning with safe-interval path planning, Phillips & Likhachev, ICRA 2011): a
/// vehicle's next route through its goals, fitted between the visits the others have committed, as the plan graph
/// predicts them. Each resource offers one safe interval per place its visit could take in the resource's order
/// (between two planned visits); an arc offers a window per place, for its direction: after the vehicles ahead
/// entered (and, for it to leave, left), before the ones behind, never against oncoming ones, within capacity.
/// The search is A* over (node, arrival heading, goal reached, safe interval), earliest arrival per state, with
/// waiting where the vehicle stands (at a node, or at an arc's hold point). The result's entry times place its
/// visits in the order (PlanGraph::commit), so that a plan that fits delays nobody.
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/motion_model.h"
#include "task_scheduler/plan_graph.h"

namespace task_scheduler
{
/// A node a route must stop at, in order, and the seconds it works there. The last goal is where the vehicle
/// stays (its parking).
struct RouteGoal
{
  map_processing::NodeId node = map_processing::kNoNode;
  double dwell = 0.0;
};

/// Where the vehicle starts: it stands on node (in the stage it holds) from time ready on, heading so; or, if arc
/// is set, it holds that arc, on its way to node, whose resource it may ask for from time ready on.
struct RouteStart
{
  map_processing::NodeId node = map_processing::kNoNode;
  double heading = 0.0;
  double ready = 0.0;
  map_processing::ArcId arc = std::numeric_limits<map_processing::ArcId>::max();
  /// Standing on node: the arc it came by (not left by again where it may not turn back), or none.
  map_processing::ArcId came_by = std::numeric_limits<map_processing::ArcId>::max();
  bool onArc() const { return arc != std::numeric_limits<map_processing::ArcId>::max(); }
};

struct TimedRoute
{
  map_processing::GraphPath path;  ///< start node to the last goal
  /// Planned grant time of each stage of ResourceModel::stages(path) after the first (the one held), and the
  /// visit in its resource's order it is planned behind (kNoVisit: at the front).
  std::vector<double> enter;
  std::vector<VisitId> after;
  std::vector<double> goal_times;  ///< when each goal's work is done (for the last: when the vehicle is there)
  double arrival = 0.0;            ///< at the last goal
};

class TimedPlanner
{
public:
  /// headway_s as the plan graph's; slack_s: how long a plan may keep a later visit waiting beyond its predicted
  /// time (predictions are estimates; the order, not the time, keeps vehicles apart); max_expansions bounds the
  /// search (then it gives up).
  TimedPlanner(const MotionModel& motion, double headway_s, double slack_s, std::size_t max_expansions = 50000);

  /// Per node: whether a vehicle may leave by the arc it came by (PhysicalModel::turn_back; empty: everywhere).
  /// Where turning in place would sweep a neighbour's footprint, routes go on and turn further on.
  void setTurnBack(std::vector<char> may_turn_back) { turn_back_ = std::move(may_turn_back); }

  /// v's route from start through goals, in time against the visits of every other vehicle as predicted. Resources
  /// marked in avoid (others' parkings) are never entered.
  /// @return nullopt if no route was found within the search bound
  std::optional<TimedRoute> plan(const PlanGraph& graph, const PlanGraph::Prediction& predicted, VehicleIndex v,
                                 const RouteStart& start, const std::vector<RouteGoal>& goals,
                                 const std::vector<char>& avoid) const;

  /// Labels expanded by the last plan().
  std::size_t lastExpansions() const { return last_expansions_; }

private:
  /// Shortest distances to node (against the direction of travel), cached.
  const std::vector<double>& distancesTo(map_processing::NodeId node) const;

  const MotionModel& motion_;
  double headway_s_;
  double slack_s_;
  std::size_t max_expansions_;
  std::vector<char> turn_back_;
  mutable std::map<map_processing::NodeId, std::vector<double>> to_;
  mutable std::size_t last_expansions_ = 0;
};

}  // namespace task_scheduler
