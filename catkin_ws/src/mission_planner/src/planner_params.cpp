#include "mission_planner/planner_params.h"

#include <cmath>
#include <utility>

namespace mission_planner
{
std::string PlannerParams::validate() const
{
  if (method != "munkres" && method != "munkres_sa" && method != "cyclic" && method != "max_demand" &&
      method != "greedy")
    return "method: unknown assignment method '" + method + "' (munkres, munkres_sa, cyclic, max_demand, greedy)";
  if (release != "on_group_done" && release != "on_pickup" && release != "unordered")
    return "release: unknown release policy '" + release + "' (on_group_done, on_pickup, unordered)";
  if (!(sa_temperature > 0.0))
    return "sa_temperature: must be > 0";
  if (!(sa_cooling > 0.0 && sa_cooling < 1.0))
    return "sa_cooling: must be in (0, 1)";
  if (sa_iterations < 0)
    return "sa_iterations: must be >= 0";
  if (cost != "distance" && cost != "time")
    return "cost: unknown cost '" + cost + "' (distance, time)";
  if (!(production_delay_s >= 0.0) || !std::isfinite(production_delay_s))
    return "production_delay_s: must be >= 0 and finite";
  if (max_pallets_per_order < 1)
    return "max_pallets_per_order: must be >= 1";
  return "";
}

std::string PlannerParams::validateForNode() const
{
  const std::string invalid = validate();
  if (invalid.empty() && release == "unordered")
    return "release: unordered is for warehousim's batch runs (MAPD tasks): through ROS the trucks' loading order is "
           "checked (on_group_done, on_pickup)";
  return invalid;
}

}  // namespace mission_planner
