#include "goto_bridge/bridge_params.h"

namespace goto_bridge
{
std::string BridgeParams::validate() const
{
  if (link.vehicle_id.empty())
    return "vehicle_id: required";
  if (link.port < 0 || link.port > 65535)
    return "port: must be in 0..65535 (0: read from port_param)";
  if (link.port == 0 && port_param.empty())
    return "port_param: needed with port 0";
  if (key_file.empty() && fleet_key_file.empty())
    return "key_file: required, or fleet_key_file (the GoTo key that proves this vehicle)";
  if (!key_file.empty() && !fleet_key_file.empty())
    return "key_file: give key_file or fleet_key_file, not both";
  // The rest of the link as the client will check it, once it has its key and its port.
  goto_protocol::GotoClientOptions ready = link;
  ready.key.fill(1);
  ready.port = link.port == 0 ? 1 : link.port;
  const std::string problem = ready.validate();
  if (!problem.empty())
    return problem;
  if (!(pose_period_s > 0.0))
    return "pose_period_s: must be > 0";
  if (!(arrive_margin_m >= 0.0))
    return "arrive_margin_m: must be >= 0";
  if (!(poll_rate_hz >= 1.0 && poll_rate_hz <= 1000.0))
    return "poll_rate_hz: must be in [1, 1000]";
  return "";
}

}  // namespace goto_bridge
