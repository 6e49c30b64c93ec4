#pragma once
/// The HTTP and WebSocket server (Boost.Beast): the page, the JSON API and a state frame to every browser at
/// rate_hz when the state changed. One network thread; actions (orders, vehicle service) run on a second thread,
/// since they wait for the planner. ROS-free.
#include <atomic>
#include <memory>
#include <string>

#include "warehouse_web/http_routes.h"
#include "warehouse_web/web_params.h"

namespace warehouse_web
{
class WebServer
{
public:
  /// Binds at once (port 0: a free one).
  /// @throws std::runtime_error "address:port: why" when it cannot listen there.
  WebServer(const WebParams& params, WebBackend backend, const StaticFiles& files);
  ~WebServer();  ///< stops and joins
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  unsigned short port() const;
  /// http://address:port/ (with ?token=T when one is asked).
  std::string url() const;
  /// Connections open now (HTTP and WebSocket).
  std::size_t connections() const;
  /// State frames sent so far, over all browsers.
  std::uint64_t framesSent() const;

  struct Impl;

private:
  std::shared_ptr<Impl> impl_;
  unsigned short port_ = 0;
};

}  // namespace warehouse_web
