#include "goto_bridge/bridge_params.h"

namespace goto_bridge
{
std::string BridgeParams::validate() const
{
  if (vehicle_id.empty())
    return "vehicle_id: required";
  if (host.empty())
    return "host: must not be empty";
  if (port < 1 || port > 65535)
    return "port: must be in 1..65535";
  if (!(heartbeat_period_s > 0.0))
    return "heartbeat_period_s: must be > 0";
  if (!(reconnect_min_s > 0.0))
    return "reconnect_min_s: must be > 0";
  if (!(reconnect_max_s >= reconnect_min_s))
    return "reconnect_max_s: must be >= reconnect_min_s";
  return "";
}

}  // namespace goto_bridge
