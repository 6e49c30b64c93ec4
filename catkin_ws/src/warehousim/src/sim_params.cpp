#include "warehousim/sim_params.h"

#include <cmath>
#include <stdexcept>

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

map_processing::VehicleMotion SimParams::motion() const
{
  return {speed, yaw_rate, turn_threshold, lift_up_s, lift_down_s};
}

warehouse_model::TimingModel SimParams::timing() const
{
  return {motion(), production_delay_s};
}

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
  if (!nonNegative(load_length))
    return "load_length: must be a finite number >= 0 (0: no load beyond the vehicle)";
  if (!nonNegative(load_width))
    return "load_width: must be a finite number >= 0 (0: no load beyond the vehicle)";
  if (!nonNegative(following_gap))
    return "following_gap: must be a finite number >= 0";
  if (!positive(turn_threshold))
    return "turn_threshold: must be a positive finite number";
  if (!nonNegative(accel))
    return "accel: must be a finite number >= 0 (0: full speed at once)";
  if (!nonNegative(yaw_accel))
    return "yaw_accel: must be a finite number >= 0 (0: full turn rate at once)";
  if (!nonNegative(bend_angle) || bend_angle > turn_threshold)
    return "bend_angle: must be a finite number in [0, turn_threshold]";
  if (!nonNegative(bend_speed) || bend_speed > speed)
    return "bend_speed: must be a finite number in [0, speed] (0: no slowing)";
  if (!positive(approach_speed) || approach_speed > speed)
    return "approach_speed: must be a positive finite number up to speed";
  return "";
}

void loadParamsFile(const std::string& path, SimParams& params)
{
  for (const warehouse_params::ParamLine& line : warehouse_params::readParamsFile(path))
  {
    try
    {
      warehouse_params::setField(params, line.name, line.value);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(path + ":" + std::to_string(line.line) + ": " + e.what());
    }
  }
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(path + ": " + invalid);
}

void makeGridComparable(SimParams& sim)
{
  sim.yaw_rate = 1000.0;  // a half turn in 3 ms: nothing a step of seconds would notice
  sim.yaw_accel = sim.accel = 0.0;
  sim.lift_up_s = sim.lift_down_s = sim.production_delay_s = 0.0;
  sim.bend_speed = sim.bend_angle = 0.0;
}

}  // namespace warehousim
