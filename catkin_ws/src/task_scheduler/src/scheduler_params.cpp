#include "task_scheduler/scheduler_params.h"

namespace task_scheduler
{
std::string SchedulerParams::validate() const
{
  if (supervisor != "banker" && supervisor != "modified_banker" && supervisor != "lookahead")
    return "supervisor: unknown supervisor '" + supervisor + "' (banker, modified_banker, lookahead)";
  if (k_routes < 1)
    return "k_routes: must be >= 1";
  if (address.empty())
    return "address: must not be empty";
  if (port < 0 || port > 65535)
    return "port: must be in 0..65535 (0: a free port the OS picks)";
  if (!(heartbeat_timeout_s > 0.0))
    return "heartbeat_timeout_s: must be > 0";
  if (max_line_bytes < 64)
    return "max_line_bytes: must be >= 64";
  return "";
}

}  // namespace task_scheduler
