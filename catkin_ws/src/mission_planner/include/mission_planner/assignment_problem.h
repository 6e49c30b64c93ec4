#pragma once
/// One instant's assignment problem (paper Section V.A): vehicles x active missions, with the
/// cost c_t(i, k) of each pair and the route behind it (for the overlap penalty of Section V.B).
#include <map_processing/lane_graph.h>
#include <map_processing/path_cache.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mission_planner/cost_matrix.h"
#include "mission_planner/mission.h"

namespace mission_planner
{
/// A vehicle as the planner sees it at time t.
struct VehicleStatus
{
  std::string name;
  /// Where its next mission would start: its position if idle, the end of its current mission if busy.
  map_processing::NodeId from = map_processing::kNoNode;
  double remaining_m = 0.0;  ///< busy: distance still to drive to finish the current mission
  bool idle = true;          ///< idle vehicles are the only ones dispatched now (X_t)
  /// Busy with no next mission: with PlannerParams::dispatch_busy it may be given one now, to start at from.
  bool takes_next = false;
  /// What it has driven so far and the time it spent moving (driving, turning, lifting; not waiting for the
  /// supervisor): its pace against the fleet's (weighPaces).
  double driven_m = 0.0;
  double moving_s = 0.0;
  /// How much longer than the fleet's usual it takes to drive (1: as usual, 2: twice as long): its driving is
  /// weighed so, so that a vehicle running slow (a weak battery, a fault) is not the one given the last pallets.
  double pace = 1.0;
};

/// The route of one (vehicle, mission) pair: vehicle -> loading station -> truck.
struct PairRoute
{
  map_processing::NodeId input = map_processing::kNoNode;  ///< the loading station chosen
  map_processing::NodeId output = map_processing::kNoNode;
  std::vector<map_processing::ArcId> arcs;  ///< sorted, unique: for overlap
  double length = CostMatrix::kForbidden;
  double arrive_s = 0.0;  ///< time costs: when it would start at the station (after those already queued)
};

/// Costs in time rather than distance (PlannerParams::cost "time"): seconds until the pallet is delivered, a
/// station's queue counted, so that vehicles spread over the stations instead of waiting at the nearest.
struct TimeCosts
{
  double speed = 0.5;   ///< m/s
  double lift_s = 2.0;  ///< a lift or a drop
  /// Per loading station: how long one visit keeps it busy (its production, or its dead end's round trip).
  std::map<map_processing::NodeId, double> service_s;
  /// Per loading station: how long the missions already on their way there keep it busy, from now.
  std::map<map_processing::NodeId, double> busy_s;
};

/// Sets each vehicle's pace: its moving time per metre driven against the fleet's (lower) median, where it is at least
/// 1.5 (below, what differs is how much of the time went to lifts and turns, not the speed), at most 4; 1 for a
/// vehicle that has driven less than 30 m yet. Over the whole run so far: a vehicle that was stopped for a while
/// counts as slow until it has driven on for a while.
void weighPaces(std::vector<VehicleStatus>& vehicles);

class AssignmentProblem
{
public:
  /// Costs of every (vehicle, mission) pair: the shortest distance from the vehicle over the best
  /// loading station of the pallet's type to the truck (plus remaining_m for busy vehicles), times its pace;
  /// CostMatrix::kForbidden where no route exists.
  /// With time, costs are the seconds of TimeCosts instead. paths: the graph's paths kept from earlier problems
  /// (the planner's; its graph must be graph), or null for a cache of this problem's own.
  AssignmentProblem(const map_processing::LaneGraph& graph, const MissionPlan& plan,
                    std::vector<VehicleStatus> vehicles, std::vector<MissionId> missions,
                    const TimeCosts* time = nullptr, map_processing::PathCache* paths = nullptr);

  const std::vector<VehicleStatus>& vehicles() const { return vehicles_; }
  const std::vector<MissionId>& missions() const { return missions_; }
  const CostMatrix& costs() const { return costs_; }
  const PairRoute& route(std::size_t vehicle, std::size_t mission) const
  {
    return routes_[vehicle * missions_.size() + mission];
  }
  const map_processing::LaneGraph& graph() const { return graph_; }
  const MissionPlan& plan() const { return plan_; }

  /// Length of the arcs two pair routes share.
  double overlap(const PairRoute& a, const PairRoute& b) const;
  /// The time costs the problem was made with, null for distances.
  const TimeCosts* timeCosts() const { return time_ ? &*time_ : nullptr; }

private:
  const map_processing::LaneGraph& graph_;
  const MissionPlan& plan_;
  std::vector<VehicleStatus> vehicles_;
  std::vector<MissionId> missions_;
  CostMatrix costs_;
  std::vector<PairRoute> routes_;  ///< row-major like costs_
  std::optional<TimeCosts> time_;
};

/// A decision: vehicle index -> mission index of an AssignmentProblem (-1: none).
using Decision = std::vector<int>;

}  // namespace mission_planner
