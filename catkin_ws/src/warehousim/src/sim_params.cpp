#include "warehousim/sim_params.h"

#include <cmath>

namespace warehousim
{
namespace
{
// Written as !(value > 0) so that NaN fails too; infinity is no speed or duration either.
bool positive(double value)
{
  return value > 0.0 && std::isfinite(value);
}

bool nonNegative(double value)
{
  return value >= 0.0 && std::isfinite(value);
}

}  // namespace

std::string SimParams::validate() const
{
  if (!positive(speed))
    return "speed: must be a positive finite number of m/s";
  if (!positive(yaw_rate))
    return "yaw_rate: must be a positive finite number of rad/s";
  if (!nonNegative(lift_up_s))
    return "lift_up_s: must be a finite number >= 0";
  if (!nonNegative(lift_down_s))
    return "lift_down_s: must be a finite number >= 0";
  if (!nonNegative(production_delay_s))
    return "production_delay_s: must be a finite number >= 0";
  if (!positive(deadlock_timeout_s))
    return "deadlock_timeout_s: must be a positive finite number";
  if (!(step_s >= 1e-6 && step_s <= 0.5))  // the clock counts nanoseconds
    return "step_s: must be in [1e-6, 0.5]";
  if (!positive(vehicle_length))
    return "vehicle_length: must be a positive finite number";
  if (!positive(vehicle_width))
    return "vehicle_width: must be a positive finite number";
  if (!nonNegative(following_gap))
    return "following_gap: must be a finite number >= 0";
  if (!positive(turn_threshold))
    return "turn_threshold: must be a positive finite number";
  return "";
}

}  // namespace warehousim
