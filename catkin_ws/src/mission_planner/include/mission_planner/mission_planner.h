#pragma once
/// The planner's core: the orders' missions, the vehicles, and the decision of which idle vehicle
/// takes which released mission now. Event-driven and ROS-free: the node and warehousim call it.
#include <map_processing/lane_graph.h>
#include <map_processing/path_cache.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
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

/// A mission a vehicle holds now, as the scheduler sees it.
struct HeldMission
{
  std::string vehicle;
  MissionId mission = 0;
  map_processing::NodeId input = map_processing::kNoNode;  ///< its loading station; kNoNode: not known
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

  /// The vehicle broke down for good: it takes no more missions (what it had comes back by returned()/stranded()).
  void removeVehicle(const std::string& name);
  /// Takes a vehicle out of service (an operator's choice; it is no fault) or back: out of service, it finishes
  /// what it holds and is given nothing new, and the rest of the fleet is planned as if it were not there.
  /// @return "" if done, else why not (a vehicle this planner does not know).
  std::string setInService(const std::string& name, bool in_service);
  const std::set<std::string>& outOfService() const { return out_of_service_; }
  /// Lane nodes and arcs broken-down vehicles block for good: from now on missions are planned round them, and
  /// those nobody can reach any more are reported undeliverable. Replaces the previous set.
  void setBlocked(const std::vector<map_processing::NodeId>& nodes, const std::vector<map_processing::ArcId>& arcs);
  /// The pallet of a picked mission is stranded on a broken-down vehicle: the mission is done again.
  void stranded(MissionId id, const std::string& reason) { book_.strand(id, reason); }
  void picked(MissionId id) { book_.pick(id); }
  void delivered(MissionId id) { book_.deliver(id); }
  /// The vehicle gave the mission back before picking (fault, re-plan): it becomes pending again.
  void returned(MissionId id) { book_.unassign(id); }

  /// Makes the plan agree with what the vehicles hold (every vehicle's missions, current then next), after a
  /// restart or a lost message. A held mission still pending here was dispatched by a predecessor (a planner
  /// that restarted): it is taken as assigned to its vehicle. An assigned one that nobody holds was dropped by
  /// the scheduler: it is pending again. Only valid for a view as of every event taken in and every
  /// dispatch this planner made. Never throws: a held mission it cannot take (unknown, or of a loading group not
  /// yet released) is a line of the result. @return one line per mission changed, for the log.
  std::vector<std::string> reconcile(const std::vector<HeldMission>& held);
  /// One held mission of reconcile(), without the check of the others: e.g. a predecessor's mission picked.
  /// @return what changed ("" if nothing). @throws std::out_of_range for a mission no order has.
  std::string adopt(const HeldMission& held);

  /// A truck order submitted while the fleet runs (an order file's XML; source names it in errors), parsed and
  /// checked against the map as a file is. Changes nothing. @throws OrderError "source:line: what is wrong".
  TruckOrder checkOrder(const std::string& xml, const std::string& source) const;
  /// A checked order's missions join the plan, pending, loaded after its truck's (OrderBook::add). @return their ids.
  std::vector<MissionId> addOrder(const TruckOrder& order) { return book_.add(order); }
  /// checkOrder, then addOrder: refused as a whole, changing nothing, if anything is wrong.
  std::vector<MissionId> submitOrder(const std::string& xml, const std::string& source)
  {
    return addOrder(checkOrder(xml, source));
  }

  const OrderBook& book() const { return book_; }
  const AssignmentStrategy& strategy() const { return *strategy_; }

private:
  std::vector<Dispatch> dispatchOnce();
  /// holders_out: leave out the vehicles holding early pallets (see dispatch()).
  std::vector<Dispatch> assignAmong(const std::vector<MissionId>& missions, std::size_t max_pairs, bool holders_out);
  bool holdsEarlyMission(const std::string& vehicle) const;
  /// Whether a vehicle may be given a mission now: idle, or (dispatch_busy) busy with no next mission.
  bool dispatchable(const VehicleStatus& vehicle) const;
  std::size_t vehiclesHoldingEarlyMissions() const;
  bool inService(const std::string& vehicle) const { return out_of_service_.count(vehicle) == 0; }

  /// Time costs now: each station's service time and the queue already on its way there.
  TimeCosts timeCosts() const;
  /// Metres a busy vehicle, last reported at `at`, still drives to finish the mission it holds: to the station if
  /// the pallet is not yet picked, then to the truck; 0 when that is unknown. Kept per vehicle until where it is,
  /// its mission or the pallet's state changes (states come on every event, and most vehicles did not move).
  double stillToDrive(const std::string& vehicle, map_processing::NodeId at);

  const map_processing::LaneGraph& full_graph_;
  std::unique_ptr<map_processing::LaneGraph> closed_;  ///< with what broken-down vehicles block closed, if any
  const map_processing::LaneGraph* graph_;             ///< what missions are planned on: closed_ or full_graph_
  std::unique_ptr<map_processing::PathCache> paths_;   ///< graph_'s paths, kept from one dispatch to the next
  std::vector<map_processing::NodeId> blocked_nodes_;  ///< closed in closed_, sorted
  std::vector<map_processing::ArcId> blocked_arcs_;
  bool dispatch_busy_;
  int max_pallets_per_order_;
  std::optional<TimeCosts> time_;                         ///< cost "time": the service times
  std::map<MissionId, map_processing::NodeId> input_of_;  ///< the station each dispatched mission goes to
  OrderBook book_;
  std::unique_ptr<AssignmentStrategy> strategy_;
  std::vector<VehicleStatus> vehicles_;
  std::size_t removed_ = 0;                                ///< vehicles broken down
  std::set<std::string> out_of_service_;                   ///< known vehicles an operator took out of service
  std::map<std::string, MissionId> mission_of_;            ///< vehicles' current missions
  std::map<std::string, map_processing::NodeId> ends_at_;  ///< where they end (their next mission's start)
  struct StillToDrive
  {
    map_processing::NodeId at = map_processing::kNoNode;
    MissionId mission = -1;
    map_processing::NodeId input = map_processing::kNoNode;
    bool picked = false;
    double metres = 0.0;
  };
  std::map<std::string, StillToDrive> still_to_drive_;  ///< stillToDrive()'s last answer per vehicle, on graph_
};

}  // namespace mission_planner
