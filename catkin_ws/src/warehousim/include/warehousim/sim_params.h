#pragma once
/// Parameters of warehousim, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace warehousim
{
struct SimParams
{
  double speed = 0.5;                 ///< m/s nominal vehicle speed
  double yaw_rate = 1.0;              ///< rad/s turning in place
  double lift_up_s = 2.0;             ///< s to lift a pallet
  double lift_down_s = 2.0;           ///< s to lower a pallet
  double production_delay_s = 5.0;    ///< a new pallet appears this long after the last is taken
  double deadlock_timeout_s = 120.0;  ///< virtual s with missions pending and nobody moving
  int seed = 1;                       ///< random seed
  double step_s = 0.05;               ///< fixed virtual time step
  double vehicle_length = 0.762;      ///< m, Table I: footprint for the collision monitor
  double vehicle_width = 0.635;       ///< m, Table I
  double following_gap = 0.3;         ///< m a vehicle keeps to the one ahead (its bumper sensor)
  double turn_threshold = 0.05;       ///< rad of heading error above which it turns in place
  /// Vehicles that drive slower or stop for a while (vehicle_faults.h): "agv_2:slow=0.5,agv_3:pause=150+100".
  std::string faults;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace warehousim
