#pragma once
/// Parameters of goto_bridge, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace goto_bridge
{
struct BridgeParams
{
  std::string vehicle_id = "";      ///< required: the id the scheduler knows this vehicle by
  std::string host = "127.0.0.1";   ///< scheduler address
  int port = 7373;                  ///< scheduler GoTo port
  double heartbeat_period_s = 1.0;  ///< s between heartbeats
  double reconnect_min_s = 0.5;     ///< first reconnect back-off
  double reconnect_max_s = 8.0;     ///< largest reconnect back-off

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace goto_bridge
