#include "warehousim/sim_params.h"

namespace warehousim
{
std::string SimParams::validate() const
{
  if (!(speed > 0.0))
    return "speed: must be > 0";
  if (!(yaw_rate > 0.0))
    return "yaw_rate: must be > 0";
  if (!(lift_up_s >= 0.0))
    return "lift_up_s: must be >= 0";
  if (!(lift_down_s >= 0.0))
    return "lift_down_s: must be >= 0";
  if (!(production_delay_s >= 0.0))
    return "production_delay_s: must be >= 0";
  if (!(deadlock_timeout_s > 0.0))
    return "deadlock_timeout_s: must be > 0";
  if (!(step_s > 0.0 && step_s <= 0.5))
    return "step_s: must be in (0, 0.5]";
  if (!(vehicle_length > 0.0))
    return "vehicle_length: must be > 0";
  if (!(vehicle_width > 0.0))
    return "vehicle_width: must be > 0";
  if (!(following_gap >= 0.0))
    return "following_gap: must be >= 0";
  if (!(turn_threshold > 0.0))
    return "turn_threshold: must be > 0";
  return "";
}

}  // namespace warehousim
