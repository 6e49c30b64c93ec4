#include "warehouse_web/http_routes.h"

#include "warehouse_web/json_text.h"

#include <goto_protocol/message.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace warehouse_web
{
namespace
{
/// goto_protocol's percent-decoding, refusing a NUL besides (no name of ours holds one). No '+' for a space: the
/// page encodes with encodeURIComponent, and a token has no spaces.
bool percentDecode(const std::string& in, std::string& out)
{
  return goto_protocol::percentDecode(in, out) && out.find('\0') == std::string::npos;
}

/// Time independent of where the two differ, so that the token cannot be guessed byte by byte.
bool constantTimeEqual(const std::string& a, const std::string& b)
{
  if (a.size() != b.size())
    return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

Response jsonResponse(http::status status, const nlohmann::json& body, unsigned version, bool keep_alive)
{
  Response response{status, version};
  response.set(http::field::content_type, "application/json");
  response.set(http::field::cache_control, "no-store");
  response.keep_alive(keep_alive);
  response.body() = jsonText(body);
  response.prepare_payload();
  return response;
}

Response jsonResponse(http::status status, const nlohmann::json& body, const Request& request)
{
  return jsonResponse(status, body, request.version(), request.keep_alive());
}

http::status statusOf(ActionResult::Outcome outcome)
{
  switch (outcome)
  {
    case ActionResult::Outcome::Done:
      return http::status::ok;
    case ActionResult::Outcome::Refused:
      return http::status::unprocessable_entity;
    case ActionResult::Outcome::NotFound:
      return http::status::not_found;
    case ActionResult::Outcome::Unavailable:
      break;
  }
  return http::status::service_unavailable;
}

Response orderResponse(const Request& request, const WebBackend& backend)
{
  if (request.body().empty())
    return errorResponse(http::status::bad_request, "the body must be a truck order's XML", request.version(),
                         request.keep_alive());
  const ActionResult result = backend.submit_order(request.body());
  if (result.outcome == ActionResult::Outcome::Unavailable)
    return errorResponse(statusOf(result.outcome), result.reason, request.version(), request.keep_alive());
  return jsonResponse(
    statusOf(result.outcome),
    {{"accepted", result.outcome == ActionResult::Outcome::Done}, {"reason", result.reason}, {"missions", result.ids}},
    request);
}

Response serviceResponse(const Request& request, const WebBackend& backend, const std::string& vehicle)
{
  const nlohmann::json body = nlohmann::json::parse(request.body(), nullptr, false);
  if (body.is_discarded() || !body.is_object() || !body.contains("in_service") || !body["in_service"].is_boolean())
    return errorResponse(http::status::bad_request, "the body must be {\"in_service\": true|false}", request.version(),
                         request.keep_alive());
  const ActionResult result = backend.set_in_service(vehicle, body["in_service"].get<bool>());
  if (result.outcome == ActionResult::Outcome::Unavailable)
    return errorResponse(statusOf(result.outcome), result.reason, request.version(), request.keep_alive());
  return jsonResponse(statusOf(result.outcome),
                      {{"ok", result.outcome == ActionResult::Outcome::Done}, {"reason", result.reason}}, request);
}

}  // namespace

StaticFiles::StaticFiles(const std::string& dir)
{
  const std::pair<const char*, const char*> page[] = {
    {"index.html", "text/html; charset=utf-8"},
    {"app.js", "text/javascript; charset=utf-8"},
    {"style.css", "text/css; charset=utf-8"},
  };
  for (const auto& [name, type] : page)
  {
    const std::string path = dir + "/" + name;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    if (!in || content.str().empty())
      throw std::runtime_error(path + ": missing or unreadable (the page's files; www_dir)");
    files_["/" + std::string(name)] = {content.str(), type};
  }
}

const std::pair<std::string, std::string>* StaticFiles::find(const std::string& path) const
{
  const auto found = files_.find(path == "/" ? "/index.html" : path);
  return found == files_.end() ? nullptr : &found->second;
}

std::string targetPath(const std::string& target)
{
  std::string path;
  if (!percentDecode(target.substr(0, target.find('?')), path))
    return "";
  return path;
}

std::string queryParam(const std::string& target, const std::string& name)
{
  const std::size_t question = target.find('?');
  if (question == std::string::npos)
    return "";
  std::istringstream query(target.substr(question + 1));
  std::string pair;
  while (std::getline(query, pair, '&'))
  {
    const std::size_t equals = pair.find('=');
    std::string key, value;
    if (!percentDecode(pair.substr(0, equals), key) || key != name)
      continue;
    if (equals != std::string::npos && percentDecode(pair.substr(equals + 1), value))
      return value;
  }
  return "";
}

Route routeOf(const std::string& path)
{
  if (path == "/api/map")
    return Route::Map;
  if (path == "/api/state")
    return Route::State;
  if (path == "/api/order")
    return Route::Order;
  if (path == "/ws")
    return Route::WebSocket;
  if (!serviceVehicle(path).empty())
    return Route::VehicleService;
  if (path == "/" || path == "/index.html" || path == "/app.js" || path == "/style.css")
    return Route::File;
  return Route::NotFound;
}

std::string serviceVehicle(const std::string& path)
{
  const std::string prefix = "/api/vehicles/", suffix = "/service";
  if (path.size() <= prefix.size() + suffix.size() || path.compare(0, prefix.size(), prefix) != 0 ||
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
    return "";
  const std::string name = path.substr(prefix.size(), path.size() - prefix.size() - suffix.size());
  return name.find('/') == std::string::npos ? name : "";
}

bool authorised(const Request& request, const std::string& token)
{
  if (token.empty())
    return true;
  const auto header = request.find(http::field::authorization);
  if (header != request.end())
  {
    const std::string value(header->value());
    const std::string bearer = "Bearer ";
    if (value.compare(0, bearer.size(), bearer) == 0 && constantTimeEqual(value.substr(bearer.size()), token))
      return true;
  }
  return constantTimeEqual(queryParam(std::string(request.target()), "token"), token);
}

Response errorResponse(http::status status, const std::string& text, unsigned version, bool keep_alive)
{
  Response response = jsonResponse(status, {{"error", text}}, version, keep_alive);
  if (status == http::status::unauthorized)
    response.set(http::field::www_authenticate, "Bearer");
  return response;
}

bool isAction(const Request& request)
{
  const Route route = routeOf(targetPath(std::string(request.target())));
  return request.method() == http::verb::post && (route == Route::Order || route == Route::VehicleService);
}

namespace
{
Response route(const Request& request, const WebBackend& backend, const StaticFiles& files)
{
  const std::string path = targetPath(std::string(request.target()));
  if (path.empty() || path.front() != '/')
    return errorResponse(http::status::bad_request, "bad target", request.version(), request.keep_alive());
  const Route route = routeOf(path);
  const bool post = route == Route::Order || route == Route::VehicleService;
  if (route == Route::NotFound)
    return errorResponse(http::status::not_found, "no such page: " + path, request.version(), request.keep_alive());
  if (route == Route::WebSocket)
    return errorResponse(http::status::bad_request, "/ws takes WebSocket upgrades only", request.version(),
                         request.keep_alive());
  const bool allowed = post ? request.method() == http::verb::post
                            : request.method() == http::verb::get || request.method() == http::verb::head;
  if (!allowed)
  {
    Response response = errorResponse(http::status::method_not_allowed, "method not allowed here", request.version(),
                                      request.keep_alive());
    response.set(http::field::allow, post ? "POST" : "GET, HEAD");
    return response;
  }
  if (route == Route::Order)
    return orderResponse(request, backend);
  if (route == Route::VehicleService)
    return serviceResponse(request, backend, serviceVehicle(path));
  Response response{http::status::ok, request.version()};
  if (route == Route::File)
  {
    const auto* file = files.find(path);
    response.set(http::field::content_type, file->second);
    response.body() = file->first;
  }
  else
  {
    response.set(http::field::content_type, "application/json");
    response.body() = route == Route::Map ? backend.map_json() : backend.state_json();
  }
  response.set(http::field::cache_control, "no-store");
  response.set("X-Content-Type-Options", "nosniff");
  response.keep_alive(request.keep_alive());
  response.prepare_payload();
  if (request.method() == http::verb::head)
    response.body().clear();
  return response;
}

}  // namespace

Response handle(const Request& request, const WebBackend& backend, const StaticFiles& files)
{
  // Whatever goes wrong below is this request's answer, not the end of the server.
  try
  {
    return route(request, backend, files);
  }
  catch (const std::exception& e)
  {
    return errorResponse(http::status::internal_server_error, std::string("internal error: ") + e.what(),
                         request.version(), false);
  }
}

}  // namespace warehouse_web
