#include "warehouse_model/timing_model.h"

#include <cmath>

namespace warehouse_model
{
std::string TimingModel::validate() const
{
  const std::string vehicle_problem = vehicle.validate();
  if (!vehicle_problem.empty())
    return vehicle_problem;
  if (!std::isfinite(production_delay_s) || production_delay_s < 0.0)
    return "production_delay_s: must be a finite number >= 0";
  return "";
}

}  // namespace warehouse_model
