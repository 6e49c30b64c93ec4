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
  if (!(chassis_length_m > 0.0))
    return "chassis_length_m: must be > 0";
  if (!(chassis_width_m > 0.0))
    return "chassis_width_m: must be > 0";
  if (!(chassis_height_m > 0.0))
    return "chassis_height_m: must be > 0";
  if (!(wheel_track_m > 0.0 && wheel_track_m < chassis_width_m))
    return "wheel_track_m: must be in (0, chassis_width_m)";
  if (!(2.0 * wheel_radius_m < chassis_length_m))
    return "wheel_radius_m: the wheel must fit under the chassis (2 * radius < chassis_length_m)";
  if (!(wheel_friction > 0.0))
    return "wheel_friction: must be > 0";
  if (!(lift_time_s >= 0.0))
    return "lift_time_s: must be >= 0";
  if (!(lift_tolerance_m > 0.0))
    return "lift_tolerance_m: must be > 0";
  if (!(truck_tolerance_m > 0.0))
    return "truck_tolerance_m: must be > 0";
  if (!(pallet_length_m > 0.0))
    return "pallet_length_m: must be > 0";
  if (!(pallet_width_m > 0.0))
    return "pallet_width_m: must be > 0";
  if (!(wall_height_m > 0.0))
    return "wall_height_m: must be > 0";
  if (!(laser_beams >= 1 && laser_beams <= 2000))
    return "laser_beams: must be in [1, 2000]";
  if (!(laser_fov_rad > 0.0 && laser_fov_rad <= 6.283185307179586))
    return "laser_fov_rad: must be in (0, 2 pi]";
  if (!(laser_range_m > 0.0))
    return "laser_range_m: must be > 0";
  if (!(laser_rate_hz > 0.0))
    return "laser_rate_hz: must be > 0";
  if (!(pose_fix_noise_rad >= 0.0))
    return "pose_fix_noise_rad: must be >= 0";
  if (!(odom_rate_hz >= 20.0))
    return "odom_rate_hz: must be >= 20 (docs/vehicle_topics.md)";
  if (!(cmd_vel_timeout_s > 0.0))
    return "cmd_vel_timeout_s: must be > 0";
  if (!(solver_iterations >= 1 && solver_iterations <= 1000))
    return "solver_iterations: must be in [1, 1000]";
  return "";
}

}  // namespace ode_simulator
