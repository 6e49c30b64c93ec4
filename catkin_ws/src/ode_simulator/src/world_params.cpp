#include "ode_simulator/world_params.h"

namespace ode_simulator
{
std::string WorldParams::validate() const
{
  if (!(step_s > 0.0 && step_s <= 0.05))
    return "step_s: must be in (0, 0.05]";
  if (!(real_time_factor >= 0.0))
    return "real_time_factor: must be >= 0";
  if (!(chassis_mass_kg > 0.0))
    return "chassis_mass_kg: must be > 0";
  if (!(wheel_radius_m > 0.0))
    return "wheel_radius_m: must be > 0";
  if (!(max_wheel_speed > 0.0))
    return "max_wheel_speed: must be > 0";
  if (!(wheel_torque_nm > 0.0))
    return "wheel_torque_nm: must be > 0";
  if (!(pallet_mass_kg >= 0.0))
    return "pallet_mass_kg: must be >= 0";
  if (!(production_delay_s >= 0.0))
    return "production_delay_s: must be >= 0";
  if (!(pose_fix_rate_hz > 0.0))
    return "pose_fix_rate_hz: must be > 0";
  if (!(pose_fix_noise_m >= 0.0))
    return "pose_fix_noise_m: must be >= 0";
  return "";
}

}  // namespace ode_simulator
