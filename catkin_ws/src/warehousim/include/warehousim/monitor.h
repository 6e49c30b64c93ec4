#pragma once
/// The independent monitor: it trusts nothing the scheduler says and watches the world itself
/// for collisions, deadlocks, loading-order violations and lost or duplicated pallets.
#include <mission_planner/mission.h>
#include <warehouse_model/loading_order.h>
#include <warehouse_model/stall_watch.h>

#include <set>
#include <string>
#include <vector>

#include "warehousim/sim_world.h"

namespace warehousim
{
class Monitor
{
public:
  /// orders: what the trucks ordered, read from the order files, not from the planner.
  /// in_order false: the trucks take their pallets in any order (mission_planner's unordered release).
  Monitor(const mission_planner::MissionPlan& orders, double deadlock_timeout_s, bool in_order = true);

  /// orders has grown by truck orders accepted while running (mission_planner's accepted_orders): their pallets are
  /// expected too, after what their trucks expected already.
  void extend(const mission_planner::MissionPlan& orders) { loading_.extend(orders); }

  /// Checks the world after a step. missions_left: whether the run is still supposed to progress.
  void check(const SimWorld& world, bool missions_left);
  /// The planner reported the mission undeliverable, with its reason: its pallet is no longer expected (and counts
  /// as loaded for the order of its truck's groups).
  void reported(mission_planner::MissionId mission);
  /// The run ended: every pallet ordered must have been delivered exactly once or reported.
  void finish(const SimWorld& world);

  int collisions() const { return collisions_; }
  int deadlocks() const { return deadlocks_; }
  int orderViolations() const { return order_violations_; }
  int lostOrDuplicated() const { return lost_or_duplicated_; }
  bool clean() const { return report_.empty(); }
  /// One line per problem, with the virtual time and who was involved.
  const std::vector<std::string>& report() const { return report_; }

private:
  void checkDelivery(const warehouse_model::Delivery& delivery);

  warehouse_model::LoadingOrder loading_;  ///< what the trucks still expect, in their order
  double deadlock_timeout_s_;
  std::size_t deliveries_seen_ = 0;
  std::set<int> pallets_seen_;
  std::vector<std::pair<std::size_t, std::size_t>> touching_;  ///< pairs overlapping at the last check, sorted
  warehouse_model::StallWatch stall_;
  int collisions_ = 0, deadlocks_ = 0, order_violations_ = 0, lost_or_duplicated_ = 0;
  std::vector<std::string> report_;
};

}  // namespace warehousim
