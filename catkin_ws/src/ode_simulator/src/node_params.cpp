#include "ode_simulator/node_params.h"

namespace ode_simulator
{
std::string NodeParams::validate() const
{
  if (map.empty())
    return "map: required (path of the floorplan MIF)";
  if (vehicles < 0)
    return "vehicles: must be >= 0";
  if (!(max_time_s >= 0.0))
    return "max_time_s: must be >= 0";
  if (!(max_control_lag_s >= 0.0))
    return "max_control_lag_s: must be >= 0";
  if (!(control_wait_timeout_s > 0.0))
    return "control_wait_timeout_s: must be > 0";
  if (!(graph_wait_s > 0.0))
    return "graph_wait_s: must be > 0";
  if (!(clock_rate_hz >= 0.0))
    return "clock_rate_hz: must be >= 0";
  return world.validate();
}

}  // namespace ode_simulator
