#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "warehouse_web/http_routes.h"

namespace warehouse_web
{
namespace
{
Request request(http::verb verb, const std::string& target, const std::string& body = "")
{
  Request r{verb, target, 11};
  r.body() = body;
  r.prepare_payload();
  return r;
}

/// A backend that records what it was asked and answers as told.
struct FakeBackend
{
  std::string xml, vehicle;
  bool in_service = true;
  ActionResult order{ActionResult::Outcome::Done, "", {4, 5}};
  ActionResult service{ActionResult::Outcome::Done, "", {}};

  WebBackend backend()
  {
    WebBackend b;
    b.map_json = [] { return std::string(R"({"map_name":"m"})"); };
    b.state_json = [] { return std::string(R"({"type":"state"})"); };
    b.revision = [] { return std::uint64_t{1}; };
    b.submit_order = [this](const std::string& x)
    {
      xml = x;
      return order;
    };
    b.set_in_service = [this](const std::string& v, bool s)
    {
      vehicle = v;
      in_service = s;
      return service;
    };
    return b;
  }
};

const StaticFiles& files()
{
  static const StaticFiles page(WAREHOUSE_WEB_WWW);
  return page;
}

TEST(HttpRoutesTest, TargetsArePercentDecodedAndTheirQueryRead)
{
  EXPECT_EQ(targetPath("/api/vehicles/agv%5F1/service?token=x"), "/api/vehicles/agv_1/service");
  EXPECT_EQ(targetPath("/a%2"), "");    // a broken escape
  EXPECT_EQ(targetPath("/a%00b"), "");  // a NUL
  EXPECT_EQ(queryParam("/ws?a=1&token=s%3Dcret", "token"), "s=cret");
  EXPECT_EQ(queryParam("/ws?tokens=1", "token"), "");
  EXPECT_EQ(queryParam("/ws", "token"), "");
}

TEST(HttpRoutesTest, EveryPathHasItsRoute)
{
  EXPECT_EQ(routeOf("/"), Route::File);
  EXPECT_EQ(routeOf("/app.js"), Route::File);
  EXPECT_EQ(routeOf("/api/map"), Route::Map);
  EXPECT_EQ(routeOf("/api/state"), Route::State);
  EXPECT_EQ(routeOf("/api/order"), Route::Order);
  EXPECT_EQ(routeOf("/ws"), Route::WebSocket);
  EXPECT_EQ(routeOf("/api/vehicles/agv_1/service"), Route::VehicleService);
  EXPECT_EQ(serviceVehicle("/api/vehicles/agv_1/service"), "agv_1");
  EXPECT_EQ(routeOf("/api/vehicles//service"), Route::NotFound);
  EXPECT_EQ(routeOf("/api/vehicles/a/b/service"), Route::NotFound);
  EXPECT_EQ(routeOf("/../etc/passwd"), Route::NotFound);  // only the page's own files are served
  EXPECT_EQ(routeOf("/www/app.js"), Route::NotFound);
}

TEST(HttpRoutesTest, TheTokenIsTakenFromTheHeaderOrTheQueryAndNothingElse)
{
  EXPECT_TRUE(authorised(request(http::verb::get, "/"), ""));
  EXPECT_FALSE(authorised(request(http::verb::get, "/"), "secret"));
  EXPECT_TRUE(authorised(request(http::verb::get, "/?token=secret"), "secret"));
  EXPECT_FALSE(authorised(request(http::verb::get, "/?token=secreT"), "secret"));
  EXPECT_FALSE(authorised(request(http::verb::get, "/?token=secre"), "secret"));
  EXPECT_FALSE(authorised(request(http::verb::get, "/?token="), "secret"));
  Request bearer = request(http::verb::get, "/api/state");
  bearer.set(http::field::authorization, "Bearer secret");
  EXPECT_TRUE(authorised(bearer, "secret"));
  bearer.set(http::field::authorization, "Basic secret");
  EXPECT_FALSE(authorised(bearer, "secret"));
}

TEST(HttpRoutesTest, ThePagesFilesAndTheJsonAreServedWithTheirTypes)
{
  FakeBackend fake;
  const WebBackend backend = fake.backend();
  const Response page = handle(request(http::verb::get, "/"), backend, files());
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_EQ(page[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_NE(page.body().find("<html"), std::string::npos);
  EXPECT_EQ(handle(request(http::verb::get, "/app.js"), backend, files())[http::field::content_type],
            "text/javascript; charset=utf-8");
  const Response map = handle(request(http::verb::get, "/api/map?token=x"), backend, files());
  EXPECT_EQ(map[http::field::content_type], "application/json");
  EXPECT_EQ(map.body(), R"({"map_name":"m"})");
  EXPECT_EQ(handle(request(http::verb::get, "/api/state"), backend, files()).body(), R"({"type":"state"})");
  const Response head = handle(request(http::verb::head, "/api/state"), backend, files());
  EXPECT_EQ(head.result(), http::status::ok);
  EXPECT_TRUE(head.body().empty());
}

TEST(HttpRoutesTest, BadRequestsAreRefusedWithTheirReason)
{
  FakeBackend fake;
  const WebBackend backend = fake.backend();
  EXPECT_EQ(handle(request(http::verb::get, "/nothing"), backend, files()).result(), http::status::not_found);
  EXPECT_EQ(handle(request(http::verb::get, "/a%zz"), backend, files()).result(), http::status::bad_request);
  EXPECT_EQ(handle(request(http::verb::get, "nothing"), backend, files()).result(), http::status::bad_request);
  const Response get_order = handle(request(http::verb::get, "/api/order"), backend, files());
  EXPECT_EQ(get_order.result(), http::status::method_not_allowed);
  EXPECT_EQ(get_order[http::field::allow], "POST");
  EXPECT_EQ(handle(request(http::verb::post, "/api/state"), backend, files()).result(),
            http::status::method_not_allowed);
  EXPECT_EQ(handle(request(http::verb::delete_, "/"), backend, files()).result(), http::status::method_not_allowed);
  EXPECT_EQ(handle(request(http::verb::get, "/ws"), backend, files()).result(), http::status::bad_request);
  EXPECT_EQ(handle(request(http::verb::post, "/api/order"), backend, files()).result(), http::status::bad_request);
  for (const char* body : {"", "not json", "[]", R"({"in_service": 1})", R"({"other": true})"})
    EXPECT_EQ(handle(request(http::verb::post, "/api/vehicles/agv_1/service", body), backend, files()).result(),
              http::status::bad_request)
      << body;
  EXPECT_TRUE(fake.xml.empty());  // nothing reached the backend
  EXPECT_TRUE(fake.vehicle.empty());
  const nlohmann::json error =
    nlohmann::json::parse(handle(request(http::verb::get, "/nothing"), backend, files()).body());
  EXPECT_EQ(error["error"], "no such page: /nothing");
}

TEST(HttpRoutesTest, AnOrderGoesToTheBackendAndItsAnswerComesBack)
{
  FakeBackend fake;
  const WebBackend backend = fake.backend();
  const std::string xml = R"(<truckOrder truck="Truck-1"><stop id="1"><pallet type="A"/></stop></truckOrder>)";
  const Response accepted = handle(request(http::verb::post, "/api/order", xml), backend, files());
  EXPECT_EQ(fake.xml, xml);
  EXPECT_EQ(accepted.result(), http::status::ok);
  EXPECT_EQ(nlohmann::json::parse(accepted.body()),
            (nlohmann::json{{"accepted", true}, {"reason", ""}, {"missions", {4, 5}}}));
  fake.order = {ActionResult::Outcome::Refused, "web-1:1: unknown truck 'Truck-9'", {}};
  const Response refused = handle(request(http::verb::post, "/api/order", xml), backend, files());
  EXPECT_EQ(refused.result(), http::status::unprocessable_entity);
  EXPECT_EQ(nlohmann::json::parse(refused.body())["reason"], "web-1:1: unknown truck 'Truck-9'");
  EXPECT_EQ(nlohmann::json::parse(refused.body())["accepted"], false);
  fake.order = {ActionResult::Outcome::Unavailable, "no mission planner", {}};
  const Response unavailable = handle(request(http::verb::post, "/api/order", xml), backend, files());
  EXPECT_EQ(unavailable.result(), http::status::service_unavailable);
  EXPECT_EQ(nlohmann::json::parse(unavailable.body())["error"], "no mission planner");
}

TEST(HttpRoutesTest, AVehiclesServiceChangeGoesToTheBackend)
{
  FakeBackend fake;
  const WebBackend backend = fake.backend();
  const Response done =
    handle(request(http::verb::post, "/api/vehicles/agv_2/service", R"({"in_service": false})"), backend, files());
  EXPECT_EQ(done.result(), http::status::ok);
  EXPECT_EQ(fake.vehicle, "agv_2");
  EXPECT_FALSE(fake.in_service);
  fake.service = {ActionResult::Outcome::NotFound, "unknown vehicle 'agv_9'", {}};
  const Response unknown =
    handle(request(http::verb::post, "/api/vehicles/agv_9/service", R"({"in_service": true})"), backend, files());
  EXPECT_EQ(unknown.result(), http::status::not_found);
  EXPECT_EQ(nlohmann::json::parse(unknown.body()),
            (nlohmann::json{{"ok", false}, {"reason", "unknown vehicle 'agv_9'"}}));
  EXPECT_TRUE(isAction(request(http::verb::post, "/api/vehicles/agv_2/service")));
  EXPECT_TRUE(isAction(request(http::verb::post, "/api/order")));
  EXPECT_FALSE(isAction(request(http::verb::get, "/api/order")));
  EXPECT_FALSE(isAction(request(http::verb::post, "/api/state")));
}

TEST(HttpRoutesTest, BytesThatAreNotUtf8AreReplacedNotThrown)
{
  // Found by the fuzzer (fuzz/web_request_fuzzer.cpp): the bytes of a target quoted in the answer ended the server.
  FakeBackend fake;
  fake.order = {ActionResult::Outcome::Refused, "web-1:1: unknown truck '\x8d\xff'", {}};
  const WebBackend backend = fake.backend();
  const Response missing = handle(request(http::verb::get, "/a%8D%FF"), backend, files());
  EXPECT_EQ(missing.result(), http::status::not_found);
  EXPECT_EQ(nlohmann::json::parse(missing.body())["error"], "no such page: /a\uFFFD\uFFFD");
  const Response refused = handle(request(http::verb::post, "/api/order", "<truckOrder/>"), backend, files());
  EXPECT_FALSE(nlohmann::json::parse(refused.body(), nullptr, false).is_discarded());
}

TEST(HttpRoutesTest, ABackendThatThrowsIsAnInternalErrorNotTheEndOfTheServer)
{
  FakeBackend fake;
  WebBackend backend = fake.backend();
  backend.state_json = []() -> std::string { throw std::runtime_error("no state"); };
  const Response response = handle(request(http::verb::get, "/api/state"), backend, files());
  EXPECT_EQ(response.result(), http::status::internal_server_error);
  EXPECT_EQ(nlohmann::json::parse(response.body())["error"], "internal error: no state");
}

TEST(HttpRoutesTest, AMissingPageFileIsNamedAtStart)
{
  try
  {
    StaticFiles("/nonexistent/www");
    FAIL() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/www/index.html"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace warehouse_web
