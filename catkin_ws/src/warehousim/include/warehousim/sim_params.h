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

/// Every field of SimParams once, by its parameter name: visit(name, field) for each, in the order of
/// config/default.yaml. The node's loader reads them all through it, and a test holds the yaml to it,
/// so that a field cannot be in one and missing from the other.
template <typename Params, typename Visit>
void visitFields(Params& p, Visit&& visit)
{
  visit("speed", p.speed);
  visit("yaw_rate", p.yaw_rate);
  visit("lift_up_s", p.lift_up_s);
  visit("lift_down_s", p.lift_down_s);
  visit("production_delay_s", p.production_delay_s);
  visit("deadlock_timeout_s", p.deadlock_timeout_s);
  visit("seed", p.seed);
  visit("step_s", p.step_s);
  visit("vehicle_length", p.vehicle_length);
  visit("vehicle_width", p.vehicle_width);
  visit("following_gap", p.following_gap);
  visit("turn_threshold", p.turn_threshold);
  visit("faults", p.faults);
}

}  // namespace warehousim
