#pragma once
/// Parameters of goto_bridge, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace goto_bridge
{
struct BridgeParams
{
  std::string vehicle_id = "";     ///< required: the id the scheduler knows this vehicle by
  std::string host = "127.0.0.1";  ///< scheduler address
  int port = 7373;                 ///< scheduler GoTo port; 0: the node reads it from port_param
  /// With port 0: the ROS parameter where the scheduler publishes the port it bound (it set its own
  /// port to 0, so several systems share a host); the node waits for it before connecting.
  std::string port_param = "/task_scheduler/bound_port";
  /// The GoTo key that proves this vehicle's HELLO: exactly one of the two. key_file: this vehicle's
  /// own key (`goto_key derive`), what a real robot should hold; fleet_key_file: the fleet key, from
  /// which the vehicle's is derived (a simulation on the scheduler's host).
  std::string key_file = "";
  std::string fleet_key_file = "";
  double heartbeat_period_s = 1.0;   ///< s between heartbeats
  double heartbeat_timeout_s = 3.0;  ///< the link is lost after this long with nothing received
  double reconnect_min_s = 0.5;      ///< first reconnect back-off
  double reconnect_max_s = 8.0;      ///< largest reconnect back-off
  double pose_period_s = 0.5;        ///< POSE reports while connected
  double arrive_margin_m = 0.02;     ///< a GOTO followed by more is ARRIVED this close to its end
  double poll_rate_hz = 20.0;        ///< the node's loop (network, vehicle status)

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace goto_bridge
