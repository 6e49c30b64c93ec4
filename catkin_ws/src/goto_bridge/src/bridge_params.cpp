#include "goto_bridge/bridge_params.h"

namespace goto_bridge
{
std::string BridgeParams::validate() const
{
  if (vehicle_id.empty())
    return "vehicle_id: required";
  if (host.empty())
    return "host: must not be empty";
  if (port < 0 || port > 65535)
    return "port: must be in 0..65535 (0: read from port_param)";
  if (port == 0 && port_param.empty())
    return "port_param: needed with port 0";
  if (key_file.empty() && fleet_key_file.empty())
    return "key_file: required, or fleet_key_file (the GoTo key that proves this vehicle)";
  if (!key_file.empty() && !fleet_key_file.empty())
    return "key_file: give key_file or fleet_key_file, not both";
  if (!(heartbeat_period_s > 0.0))
    return "heartbeat_period_s: must be > 0";
  if (!(heartbeat_timeout_s > heartbeat_period_s))
    return "heartbeat_timeout_s: must be > heartbeat_period_s";
  if (!(reconnect_min_s > 0.0))
    return "reconnect_min_s: must be > 0";
  if (!(reconnect_max_s >= reconnect_min_s))
    return "reconnect_max_s: must be >= reconnect_min_s";
  if (!(pose_period_s > 0.0))
    return "pose_period_s: must be > 0";
  if (!(arrive_margin_m >= 0.0))
    return "arrive_margin_m: must be >= 0";
  if (!(poll_rate_hz >= 1.0 && poll_rate_hz <= 1000.0))
    return "poll_rate_hz: must be in [1, 1000]";
  return "";
}

}  // namespace goto_bridge
