#pragma once
/// Parameters of goto_bridge, with their defaults (config/default.yaml mirrors them).
#include <string>

#include <warehouse_params/fields.h>

#include "goto_protocol/client.h"

namespace goto_bridge
{
struct BridgeParams
{
  /// The GoTo link: vehicle_id (required: the id the scheduler knows this vehicle by), host, port,
  /// heartbeat_period_s, heartbeat_timeout_s, reconnect_min_s, reconnect_max_s, as the node's
  /// parameters of those names set them; the others keep goto_protocol's defaults. Two differ from
  /// GotoClientOptions: port 0 means "read it from port_param", and the key is not set here but
  /// loaded by the Bridge from key_file or fleet_key_file.
  goto_protocol::GotoClientOptions link;
  /// With port 0: the ROS parameter where the scheduler publishes the port it bound (it set its own
  /// port to 0, so several systems share a host); the node waits for it before connecting.
  std::string port_param = "/task_scheduler/bound_port";
  /// The GoTo key that proves this vehicle's HELLO: exactly one of the two. key_file: this vehicle's
  /// own key (`goto_key derive`), what a real robot should hold; fleet_key_file: the fleet key, from
  /// which the vehicle's is derived (a simulation on the scheduler's host).
  std::string key_file = "";
  std::string fleet_key_file = "";
  double pose_period_s = 0.5;     ///< POSE reports while connected
  double arrive_margin_m = 0.02;  ///< a GOTO followed by more is ARRIVED this close to its end
  double poll_rate_hz = 20.0;     ///< the node's loop (network, vehicle status)

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, BridgeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("vehicle_id", p.link.vehicle_id);
  visit("host", p.link.host);
  visit("port", p.link.port);
  visit("port_param", p.port_param);
  visit("key_file", p.key_file);
  visit("fleet_key_file", p.fleet_key_file);
  visit("heartbeat_period_s", p.link.heartbeat_period_s);
  visit("heartbeat_timeout_s", p.link.heartbeat_timeout_s);
  visit("reconnect_min_s", p.link.reconnect_min_s);
  visit("reconnect_max_s", p.link.reconnect_max_s);
  visit("pose_period_s", p.pose_period_s);
  visit("arrive_margin_m", p.arrive_margin_m);
  visit("poll_rate_hz", p.poll_rate_hz);
}

}  // namespace goto_bridge
