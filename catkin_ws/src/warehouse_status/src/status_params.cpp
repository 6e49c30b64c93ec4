#include "warehouse_status/status_params.h"

#include <cmath>

namespace warehouse_status
{
std::string StatusParams::validate() const
{
  if (!(progress_period_s > 0.0))
    return "progress_period_s: must be > 0";
  if (!(publish_period_s > 0.0))
    return "publish_period_s: must be > 0";
  if (!(deadlock_timeout_s > 0.0))
    return "deadlock_timeout_s: must be > 0";
  if (!(production_delay_s >= 0.0) || !std::isfinite(production_delay_s))
    return "production_delay_s: must be a finite number >= 0";
  return "";
}

}  // namespace warehouse_status
