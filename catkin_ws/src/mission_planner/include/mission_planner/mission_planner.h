#pragma once
/// The planner's core: the orders' missions, the vehicles, and the decision of which idle vehicle
/// takes which released mission now. Event-driven and ROS-free: the node and warehousim call it.
#include <map_processing/lane_graph.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mission_planner/assignment_strategy.h"
#include "mission_planner/order_book.h"
#include "mission_planner/planner_params.h"

namespace mission_planner
{
/// One mission handed to one vehicle.
struct Dispatch
{
  std::string vehicle;
  MissionId mission = 0;
  map_processing::NodeId input = map_processing::kNoNode;   ///< loading station to pick at
  map_processing::NodeId output = map_processing::kNoNode;  ///< truck
  double cost = 0.0;                                        ///< m, c_t(i, k)
};

class MissionPlanner
{
public:
  /// @throws std::invalid_argument if params are invalid.
  MissionPlanner(const map_processing::LaneGraph& graph, MissionPlan plan, const PlannerParams& params);

  /// Adds or updates a vehicle: where it is (idle) or where its current mission ends (busy; for a
  /// mission this planner dispatched, it knows the end itself and status.from may be where it is).
  void updateVehicle(const VehicleStatus& status);

  /// Assigns released missions to idle vehicles and marks them assigned. Missions of the trucks'
  /// current loading groups go first; under on_pickup, later groups' missions then fill idle
  /// vehicles, while at least one vehicle stays free of them. Missions no vehicle can reach are
  /// marked undeliverable with the reason.
  std::vector<Dispatch> dispatch();

  void picked(MissionId id) { book_.pick(id); }
  void delivered(MissionId id) { book_.deliver(id); }
  /// The vehicle gave the mission back before picking (fault, re-plan): it becomes pending again.
  void returned(MissionId id) { book_.unassign(id); }

  const OrderBook& book() const { return book_; }
  const AssignmentStrategy& strategy() const { return *strategy_; }

private:
  /// holders_out: leave out the vehicles holding early pallets (see dispatch()).
  std::vector<Dispatch> assignAmong(const std::vector<MissionId>& missions, std::size_t max_pairs, bool holders_out);
  bool holdsEarlyMission(const std::string& vehicle) const;
  /// Whether a vehicle may be given a mission now: idle, or (dispatch_busy) busy with no next mission.
  bool dispatchable(const VehicleStatus& vehicle) const;
  std::size_t vehiclesHoldingEarlyMissions() const;

  /// Time costs now: each station's service time and the queue already on its way there.
  TimeCosts timeCosts() const;

  const map_processing::LaneGraph& graph_;
  bool dispatch_busy_;
  std::optional<TimeCosts> time_;                         ///< cost "time": the service times
  std::map<MissionId, map_processing::NodeId> input_of_;  ///< the station each dispatched mission goes to
  OrderBook book_;
  std::unique_ptr<AssignmentStrategy> strategy_;
  std::vector<VehicleStatus> vehicles_;
  std::map<std::string, MissionId> mission_of_;            ///< vehicles' current missions
  std::map<std::string, map_processing::NodeId> ends_at_;  ///< where they end (their next mission's start)
};

}  // namespace mission_planner
