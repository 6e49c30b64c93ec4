#include "task_scheduler/scheduler_params.h"

#include <cmath>

namespace task_scheduler
{
std::string SchedulerParams::validate() const
{
  if (supervisor != "tpg" && supervisor != "banker" && supervisor != "modified_banker" && supervisor != "lookahead")
    return "supervisor: unknown supervisor '" + supervisor + "' (tpg, banker, modified_banker, lookahead)";
  if (!(tpg_headway_s >= 0.0) || !std::isfinite(tpg_headway_s))
    return "tpg_headway_s: must be >= 0 and finite";
  if (!(tpg_slack_s >= 0.0) || !std::isfinite(tpg_slack_s))
    return "tpg_slack_s: must be >= 0 and finite";
  if (tpg_orders < 1)
    return "tpg_orders: must be >= 1";
  if (tpg_plans_max < 0)
    return "tpg_plans_max: must be >= 0 (0: no bound)";
  if (!(tpg_retry_s >= 0.0) || !std::isfinite(tpg_retry_s))
    return "tpg_retry_s: must be >= 0 and finite";
  if (tpg_retry_above < 0)
    return "tpg_retry_above: must be >= 0 (0: always)";
  if (k_routes < 1)
    return "k_routes: must be >= 1";
  if (address.empty())
    return "address: must not be empty";
  if (port < 0 || port > 65535)
    return "port: must be in 0..65535 (0: a free port the OS picks)";
  if (!(heartbeat_timeout_s > 0.0))
    return "heartbeat_timeout_s: must be > 0";
  if (!(breakdown_timeout_s >= 0.0) || !std::isfinite(breakdown_timeout_s))
    return "breakdown_timeout_s: must be >= 0 and finite (0: never)";
  if (!(trapped_timeout_s >= 0.0) || !std::isfinite(trapped_timeout_s))
    return "trapped_timeout_s: must be >= 0 and finite (0: never)";
  if (max_line_bytes < 64)
    return "max_line_bytes: must be >= 64";
  if (max_connections < 1)
    return "max_connections: must be >= 1";
  return "";
}

}  // namespace task_scheduler
