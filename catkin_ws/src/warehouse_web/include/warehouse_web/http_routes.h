#pragma once
/// What the server answers to each request, without the network: the routes, the token check, the page's files
/// and the JSON of the actions' answers. ROS-free; web_server.h puts it on sockets.
#include <boost/beast/http.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace warehouse_web
{
namespace http = boost::beast::http;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

/// What an action (an order, a vehicle's service) came to.
struct ActionResult
{
  enum class Outcome
  {
    Done,
    Refused,      ///< the planner said no (reason), 422
    NotFound,     ///< no such vehicle, 404
    Unavailable,  ///< nobody to ask (no planner running, e.g. beside a bag played back) or no answer in time, 503
  };
  Outcome outcome = Outcome::Done;
  std::string reason;
  std::vector<std::uint32_t> ids;  ///< an accepted order's missions
};

/// Where the server's answers come from. Every member is called from the server's threads: each must be thread-safe.
struct WebBackend
{
  std::function<std::string()> map_json;    ///< GET /api/map
  std::function<std::string()> state_json;  ///< GET /api/state and every WebSocket frame
  std::function<std::uint64_t()> revision;  ///< changes whenever state_json would: frames go only on a change
  std::function<ActionResult(const std::string& xml)> submit_order;
  std::function<ActionResult(const std::string& vehicle, bool in_service)> set_in_service;
};

/// The page: index.html, app.js and style.css, read once at start.
class StaticFiles
{
public:
  /// @throws std::runtime_error naming the file that is missing or unreadable.
  explicit StaticFiles(const std::string& dir);
  /// The file's content and type for a target ("/" is index.html); nullptr if none of the page's.
  const std::pair<std::string, std::string>* find(const std::string& path) const;

private:
  std::map<std::string, std::pair<std::string, std::string>> files_;  ///< "/app.js" -> (content, content type)
};

enum class Route
{
  File,
  Map,
  State,
  Order,
  VehicleService,
  WebSocket,
  NotFound,
};

/// The target's path without its query, percent-decoded; "" if the encoding is broken.
std::string targetPath(const std::string& target);
/// The value of a query parameter of the target ("" if absent).
std::string queryParam(const std::string& target, const std::string& name);
/// The route of a path (targetPath's).
Route routeOf(const std::string& path);
/// The vehicle of /api/vehicles/<name>/service ("" if the path is not that).
std::string serviceVehicle(const std::string& path);

/// Whether the request carries the token (Authorization: Bearer T, or ?token=T); any request when token is empty.
/// Compared in constant time.
bool authorised(const Request& request, const std::string& token);

/// A JSON error answer: {"error": text}.
Response errorResponse(http::status status, const std::string& text, unsigned version, bool keep_alive);

/// The answer to a request that is not a WebSocket upgrade and has passed the token check. Actions call the backend
/// (they may block for the planner: the server calls this off its network thread for them). Never throws: an
/// exception of the backend's is a 500 with its text.
Response handle(const Request& request, const WebBackend& backend, const StaticFiles& files);
/// Whether handle() may block on the backend's actions (POST /api/order, /api/vehicles/.../service).
bool isAction(const Request& request);

}  // namespace warehouse_web
