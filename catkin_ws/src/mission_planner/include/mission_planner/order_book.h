#pragma once
/// The state of every mission and which may be assigned or delivered now (loading order).
#include <string>
#include <utility>
#include <vector>

#include "mission_planner/mission.h"

namespace mission_planner
{
enum class ReleasePolicy
{
  OnGroupDone,  ///< paper: group k+1 is assignable only when every pallet of group k is delivered
  OnPickup,     ///< later groups may be fetched early; their pallets wait until the truck may take them
  /// No loading order: a truck takes its pallets in any order, all may be fetched at once. MAPD tasks are so
  /// (a delivery cell takes what comes), and cross-docking; trucks that unload at stops are not.
  Unordered
};

/// "on_group_done", "on_pickup" or "unordered". @throws std::invalid_argument naming the value otherwise.
ReleasePolicy parseReleasePolicy(const std::string& name);

enum class MissionState
{
  Pending,       ///< not assigned
  Assigned,      ///< a vehicle is on its way to the loading station
  Picked,        ///< the pallet is on a vehicle
  Delivered,     ///< the truck has it
  Undeliverable  ///< reported with a reason; counts as finished for the loading order
};

/// Nothing is lost: every mission ends Delivered or Undeliverable, and every transition is checked.
class OrderBook
{
public:
  OrderBook(MissionPlan plan, ReleasePolicy policy);

  const MissionPlan& plan() const { return plan_; }
  ReleasePolicy policy() const { return policy_; }
  MissionState state(MissionId id) const { return state_.at(id); }
  const std::string& reason(MissionId id) const { return reason_.at(id); }

  /// Pending missions that may be assigned now, in id order; under OnPickup the truck's current
  /// group comes first.
  std::vector<MissionId> assignable() const;
  /// Whether the mission's group is its truck's current one (the truck may take the pallet now).
  bool mayDeliver(MissionId id) const;
  /// The truck's current loading group: the first with a mission not yet finished; groups.size() when done.
  int currentGroup(const std::string& truck) const;

  /// A truck order that came while the fleet runs: its missions join the plan, pending, its loading groups after
  /// its truck's (appendMissions). @return their ids.
  std::vector<MissionId> add(const TruckOrder& order);

  /// @throws std::logic_error naming the mission on a transition out of order.
  void assign(MissionId id);
  /// A vehicle gave its mission back before picking (fault, re-plan): Assigned -> Pending.
  void unassign(MissionId id);
  /// The vehicle carrying the mission's pallet broke down: that pallet is stranded (reason says where) and the
  /// mission is done again with another one: Picked -> Pending.
  void strand(MissionId id, const std::string& reason);
  /// Pallets left on broken-down vehicles, with where, in the order reported.
  const std::vector<std::pair<MissionId, std::string>>& stranded() const { return stranded_; }
  void pick(MissionId id);
  void deliver(MissionId id);
  void markUndeliverable(MissionId id, const std::string& reason);

  std::size_t count(MissionState state) const;
  bool complete() const;

private:
  void expect(MissionId id, MissionState expected, const char* action) const;
  bool finished(MissionId id) const;
  /// Whether every pallet of the truck's groups before the mission's is on a vehicle or finished (OnPickup).
  bool earlierPicked(const Mission& mission) const;

  MissionPlan plan_;
  ReleasePolicy policy_;
  std::vector<MissionState> state_;
  std::vector<std::string> reason_;
  std::vector<std::pair<MissionId, std::string>> stranded_;
};

}  // namespace mission_planner
