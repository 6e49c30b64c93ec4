#pragma once
/// Parameters of warehouse_web, with their defaults (config/default.yaml mirrors them).
#include <warehouse_params/fields.h>

#include <cstdint>
#include <string>

namespace warehouse_web
{
struct WebParams
{
  /// Where the server listens. Loopback by default: anything beyond it needs the token.
  std::string address = "127.0.0.1";
  int port = 8080;  ///< 0: a free one (the node prints it and sets ~bound_port)
  /// Required of every request (Authorization: Bearer T, or ?token=T) when address is beyond loopback; empty there:
  /// the node makes a random one and prints the address with it. Empty on loopback: none asked.
  std::string token = "";
  std::string www_dir = "";     ///< the page's files; empty: the package's www/
  double rate_hz = 5.0;         ///< state frames per second to every browser
  int max_body_bytes = 65536;   ///< larger requests are refused (413)
  int max_clients = 32;         ///< connections at once; more are refused (503)
  int alarm_limit = 100;        ///< the latest alarms kept and sent
  double service_wait_s = 1.0;  ///< s an order or a service change waits for the planner's service to be there

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
  /// Whether address is a loopback address (127.0.0.0/8, ::1, localhost).
  bool loopback() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, WebParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("address", p.address);
  visit("port", p.port);
  visit("token", p.token);
  visit("www_dir", p.www_dir);
  visit("rate_hz", p.rate_hz);
  visit("max_body_bytes", p.max_body_bytes);
  visit("max_clients", p.max_clients);
  visit("alarm_limit", p.alarm_limit);
  visit("service_wait_s", p.service_wait_s);
}

}  // namespace warehouse_web
