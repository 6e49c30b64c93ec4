/// libFuzzer harness of what the server makes of a request: any bytes as what a browser (or anyone who can reach
/// the port) sends, through Beast's parser with the server's limits, the token check and the routes. A parse error
/// is the documented answer to bytes that are not HTTP; anything escaping handle(), an answer that is not one of
/// the statuses the routes give (a 500 is handle() catching a bug), a JSON answer that does not parse, a sanitizer
/// report or a hang is a bug.
#include <boost/beast/core/flat_buffer.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "warehouse_web/http_routes.h"

namespace web = warehouse_web;

namespace
{
web::WebBackend backend()
{
  web::WebBackend b;
  b.map_json = [] { return std::string(R"({"map_name":"fuzz"})"); };
  b.state_json = [] { return std::string(R"({"type":"state"})"); };
  b.revision = [] { return std::uint64_t{1}; };
  // The XML's length decides the answer, so that every outcome is reached.
  b.submit_order = [](const std::string& xml) {
    return web::ActionResult{static_cast<web::ActionResult::Outcome>(xml.size() % 4), "why", {1, 2}};
  };
  b.set_in_service = [](const std::string& vehicle, bool) {
    return web::ActionResult{static_cast<web::ActionResult::Outcome>(vehicle.size() % 4), "why", {}};
  };
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const web::StaticFiles files(WAREHOUSE_WEB_WWW);
  static const web::WebBackend fake = backend();
  static const std::set<unsigned> statuses = {200, 400, 404, 405, 422, 503};
  web::http::request_parser<web::http::string_body> parser;
  parser.body_limit(65536);
  parser.header_limit(8192);
  parser.eager(true);
  boost::beast::error_code error;
  parser.put(boost::asio::buffer(data, size), error);
  if (error || !parser.is_done())
    return 0;
  const web::Request request = parser.release();
  (void)web::authorised(request, "t0ken");
  const std::string target(request.target());
  (void)web::queryParam(target, "token");
  const web::Response response = web::handle(request, fake, files);
  if (statuses.count(response.result_int()) == 0)
    std::abort();
  const bool file = web::routeOf(web::targetPath(target)) == web::Route::File && response.result_int() == 200;
  if (!file && request.method() != web::http::verb::head &&
      nlohmann::json::parse(response.body(), nullptr, false).is_discarded())
    std::abort();
  return 0;
}
