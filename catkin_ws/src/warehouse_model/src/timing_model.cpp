#include "warehouse_model/timing_model.h"

#include <cmath>

namespace warehouse_model
{
namespace
{
bool positive(double x)
{
  return std::isfinite(x) && x > 0.0;
}

bool nonNegative(double x)
{
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

std::string TimingModel::validate() const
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
  return "";
}

}  // namespace warehouse_model
