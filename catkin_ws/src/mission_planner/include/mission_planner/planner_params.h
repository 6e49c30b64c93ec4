#pragma once
/// Parameters of mission_planner, with their defaults (config/default.yaml mirrors them).
#include <string>

#include "mission_planner/truck_order.h"

namespace mission_planner
{
struct PlannerParams
{
  std::string method = "munkres_sa";      ///< assignment strategy: munkres, munkres_sa, cyclic, max_demand, greedy
  std::string release = "on_group_done";  ///< when a later loading group may start: on_group_done (paper) or on_pickup
  double sa_temperature = 5800.0;         ///< simulated annealing start temperature T
  double sa_cooling = 0.6;                ///< cooling constant alpha, in (0, 1)
  int sa_iterations = 10;                 ///< I_max, >= 0
  int seed = 1;                           ///< random seed, deterministic for a seed
  /// Most pallets one truck's order may ask for (each is a mission the planner keeps and plans)
  int max_pallets_per_order = kDefaultMaxPalletsPerOrder;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace mission_planner
