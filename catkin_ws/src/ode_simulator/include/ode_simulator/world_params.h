#pragma once
/// Parameters of ode_simulator, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace ode_simulator
{
struct WorldParams
{
  double step_s = 0.005;            ///< fixed physics step
  double real_time_factor = 0.0;    ///< 1 = wall-clock pace, 0 = as fast as possible
  double chassis_mass_kg = 150.0;   ///< Table I
  double wheel_radius_m = 0.1;      ///< Table I
  double max_wheel_speed = 20.0;    ///< rad/s, Table I
  double wheel_torque_nm = 40.0;    ///< motor torque limit
  double pallet_mass_kg = 50.0;     ///< mass of a loaded pallet
  double production_delay_s = 5.0;  ///< a new pallet appears this long after the last is taken
  bool laser = true;                ///< simulate laser scans
  double pose_fix_rate_hz = 2.0;    ///< absolute pose fix rate
  double pose_fix_noise_m = 0.02;   ///< pose fix standard deviation

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace ode_simulator
