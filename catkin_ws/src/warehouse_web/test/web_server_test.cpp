// The server on real sockets (127.0.0.1, a free port): a client's view of routes, limits, the token, the
// WebSocket frames and actions that wait.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "warehouse_web/web_server.h"

namespace warehouse_web
{
namespace
{
namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

struct Fixture
{
  std::atomic<std::uint64_t> revision{1};
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  bool block_orders = false;

  WebBackend backend()
  {
    WebBackend b;
    b.map_json = [] { return std::string(R"({"map_name":"m"})"); };
    b.state_json = [this] { return nlohmann::json{{"type", "state"}, {"revision", revision.load()}}.dump(); };
    b.revision = [this] { return revision.load(); };
    b.submit_order = [this](const std::string&)
    {
      if (block_orders)
        released.wait();
      return ActionResult{ActionResult::Outcome::Done, "", {1}};
    };
    b.set_in_service = [](const std::string&, bool) { return ActionResult{}; };
    return b;
  }
};

WebParams loopback(int max_clients = 32)
{
  WebParams params;
  params.port = 0;
  params.rate_hz = 50.0;
  params.max_clients = max_clients;
  return params;
}

const StaticFiles& files()
{
  static const StaticFiles page(WAREHOUSE_WEB_WWW);
  return page;
}

/// A connected socket whose reads give up after 5 s, so that a server that fails to answer fails the test.
tcp::socket connect(net::io_context& io, unsigned short port)
{
  tcp::socket socket(io);
  socket.connect({net::ip::make_address("127.0.0.1"), port});
  const timeval timeout{5, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  return socket;
}

http::response<http::string_body> exchange(tcp::socket& socket, Request request)
{
  request.set(http::field::host, "127.0.0.1");
  request.prepare_payload();
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return response;
}

http::response<http::string_body> fetch(unsigned short port, http::verb verb, const std::string& target,
                                        const std::string& body = "")
{
  net::io_context io;
  tcp::socket socket = connect(io, port);
  Request request{verb, target, 11};
  request.body() = body;
  return exchange(socket, request);
}

/// Raw bytes in, the status line out.
std::string statusLine(unsigned short port, const std::string& bytes)
{
  net::io_context io;
  tcp::socket socket = connect(io, port);
  net::write(socket, net::buffer(bytes));
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  beast::error_code error;
  http::read(socket, buffer, response, error);
  return error ? "error: " + error.message() : std::to_string(response.result_int());
}

TEST(WebServerTest, ServesThePageAndTheApiOnAFreePort)
{
  Fixture fixture;
  WebServer server(loopback(), fixture.backend(), files());
  ASSERT_NE(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  const auto page = fetch(server.port(), http::verb::get, "/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_NE(page.body().find("<html"), std::string::npos);
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/api/map").body(), R"({"map_name":"m"})");
  EXPECT_EQ(nlohmann::json::parse(fetch(server.port(), http::verb::get, "/api/state").body())["revision"], 1);
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/missing").result(), http::status::not_found);
}

TEST(WebServerTest, ABusyPortIsAnErrorNamingTheAddress)
{
  Fixture fixture;
  WebServer first(loopback(), fixture.backend(), files());
  WebParams params = loopback();
  params.port = first.port();
  try
  {
    WebServer second(params, fixture.backend(), files());
    FAIL() << "two servers on one port";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
}

TEST(WebServerTest, OversizeAndBrokenRequestsAreRefusedAndTheServerGoesOn)
{
  Fixture fixture;
  WebParams params = loopback();
  params.max_body_bytes = 2048;
  WebServer server(params, fixture.backend(), files());
  EXPECT_EQ(fetch(server.port(), http::verb::post, "/api/order", std::string(4096, 'x')).result(),
            http::status::payload_too_large);
  EXPECT_EQ(statusLine(server.port(), "GET / HTTP/1.1\r\nX-Big: " + std::string(20000, 'y') + "\r\n\r\n"), "431");
  EXPECT_EQ(statusLine(server.port(), "NOT HTTP AT ALL\r\n\r\n"), "400");
  EXPECT_EQ(statusLine(server.port(), "GET / HTTP/1.1\r\nContent-Length: -5\r\n\r\n"), "400");
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/api/state").result(), http::status::ok);
}

TEST(WebServerTest, BeyondLoopbackEveryRequestAndTheWebSocketNeedTheToken)
{
  Fixture fixture;
  WebParams params = loopback();
  params.address = "0.0.0.0";
  params.token = "s3cret";
  WebServer server(params, fixture.backend(), files());
  EXPECT_EQ(server.url(), "http://0.0.0.0:" + std::to_string(server.port()) + "/?token=s3cret");
  for (const char* target : {"/", "/api/state", "/api/map", "/app.js", "/api/state?token=wrong"})
    EXPECT_EQ(fetch(server.port(), http::verb::get, target).result(), http::status::unauthorized) << target;
  EXPECT_EQ(fetch(server.port(), http::verb::post, "/api/order", "<truckOrder/>").result(), http::status::unauthorized);
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/?token=s3cret").result(), http::status::ok);
  {
    net::io_context io;
    websocket::stream<tcp::socket> ws(connect(io, server.port()));
    beast::error_code error;
    ws.handshake("127.0.0.1", "/ws", error);
    EXPECT_TRUE(error) << "a WebSocket without the token was accepted";
  }
  net::io_context io;
  websocket::stream<tcp::socket> ws(connect(io, server.port()));
  ws.handshake("127.0.0.1", "/ws?token=s3cret");
  beast::flat_buffer buffer;
  ws.read(buffer);
  EXPECT_EQ(nlohmann::json::parse(beast::buffers_to_string(buffer.data()))["type"], "state");
}

TEST(WebServerTest, ABrowserGetsAFrameAtOnceAndThenOneForEachChangeOnly)
{
  Fixture fixture;
  WebServer server(loopback(), fixture.backend(), files());
  net::io_context io;
  websocket::stream<tcp::socket> ws(connect(io, server.port()));
  ws.handshake("127.0.0.1", "/ws");
  beast::flat_buffer buffer;
  ws.read(buffer);
  EXPECT_EQ(nlohmann::json::parse(beast::buffers_to_string(buffer.data()))["revision"], 1);
  buffer.clear();
  // At 50 Hz, 0.3 s without a change sends nothing more (the first frame counts once its write completes).
  for (int k = 0; k < 500 && server.framesSent() < 1; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server.framesSent(), 1u);
  fixture.revision = 2;
  ws.read(buffer);
  EXPECT_EQ(nlohmann::json::parse(beast::buffers_to_string(buffer.data()))["revision"], 2);
  // A browser that sends a message over the limit is dropped.
  ws.write(net::buffer(std::string(10000, 'z')));
  buffer.clear();
  beast::error_code error;
  while (!error)
    ws.read(buffer, error);
  EXPECT_NE(error, beast::error_code()) << "the oversize message was taken";
}

TEST(WebServerTest, ConnectionsBeyondMaxClientsAreRefusedUntilOneCloses)
{
  Fixture fixture;
  WebServer server(loopback(2), fixture.backend(), files());
  net::io_context io;
  tcp::socket a = connect(io, server.port()), b = connect(io, server.port());
  EXPECT_EQ(exchange(a, {http::verb::get, "/api/state", 11}).result(), http::status::ok);
  EXPECT_EQ(exchange(b, {http::verb::get, "/api/state", 11}).result(), http::status::ok);
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/api/state").result(), http::status::service_unavailable);
  a.close();
  for (int k = 0; k < 500 && server.connections() > 1; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/api/state").result(), http::status::ok);
}

TEST(WebServerTest, AnOrderWaitingForThePlannerHoldsNobodyElseBack)
{
  Fixture fixture;
  fixture.block_orders = true;
  WebServer server(loopback(), fixture.backend(), files());
  auto order = std::async(std::launch::async,
                          [&] { return fetch(server.port(), http::verb::post, "/api/order", "<truckOrder/>"); });
  EXPECT_EQ(order.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);     // it waits ...
  EXPECT_EQ(fetch(server.port(), http::verb::get, "/api/state").result(), http::status::ok);  // ... others do not
  fixture.release.set_value();
  EXPECT_EQ(order.get().result(), http::status::ok);
}

TEST(WebServerTest, StoppingWithBrowsersConnectedEndsAtOnce)
{
  Fixture fixture;
  net::io_context io;
  auto server = std::make_unique<WebServer>(loopback(), fixture.backend(), files());
  websocket::stream<tcp::socket> ws(connect(io, server->port()));
  ws.handshake("127.0.0.1", "/ws");
  tcp::socket idle = connect(io, server->port());
  for (int k = 0; k < 500 && server->connections() < 2; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  server.reset();  // joins; a hang here fails the test by its time limit
  beast::flat_buffer buffer;
  beast::error_code error;
  while (!error)
    ws.read(buffer, error);
  EXPECT_TRUE(error);
}

}  // namespace
}  // namespace warehouse_web
