#pragma once
/// Parameters of mission_planner, with their defaults (config/default.yaml mirrors them).
#include <warehouse_params/fields.h>

#include <string>

#include "mission_planner/truck_order.h"

namespace mission_planner
{
struct PlannerParams
{
  std::string method = "munkres_sa";  ///< assignment strategy: munkres, munkres_sa, cyclic, max_demand, greedy
  /// when a later loading group may start: on_group_done (paper) or on_pickup; unordered (no loading order, MAPD
  /// tasks) in warehousim's batch runs only
  std::string release = "on_group_done";
  double sa_temperature = 5800.0;  ///< simulated annealing start temperature T
  double sa_cooling = 0.6;         ///< cooling constant alpha, in (0, 1)
  int sa_iterations = 10;          ///< I_max, >= 0
  int seed = 1;                    ///< random seed, deterministic for a seed
  /// Also dispatch a busy vehicle that has no next mission yet: its next one starts where the current one ends,
  /// so it goes from truck to station with no trip towards its dock between (the paper dispatches idle vehicles
  /// only, false).
  bool dispatch_busy = false;
  /// What a pair costs: "distance" (the paper's c_t(i, k), metres) or "time" (seconds until the pallet is
  /// delivered, the queues at the loading stations counted: with the vehicles' motion the lane graph carries,
  /// LaneGraph::motion, and the production delay below).
  std::string cost = "distance";
  double production_delay_s = 5.0;  ///< s between a pallet taken and the next one, for time costs
  /// Most pallets one truck's order may ask for (each is a mission the planner keeps and plans)
  int max_pallets_per_order = kDefaultMaxPalletsPerOrder;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
  /// validate(), and what the ROS node cannot take: the release "unordered" (warehouse_status and the fleet's
  /// monitor check the trucks' loading order there).
  std::string validateForNode() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, PlannerParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("method", p.method);
  visit("release", p.release);
  visit("sa_temperature", p.sa_temperature);
  visit("sa_cooling", p.sa_cooling);
  visit("sa_iterations", p.sa_iterations);
  visit("seed", p.seed);
  visit("dispatch_busy", p.dispatch_busy);
  visit("cost", p.cost);
  visit("production_delay_s", p.production_delay_s);
  visit("max_pallets_per_order", p.max_pallets_per_order);
}

}  // namespace mission_planner
