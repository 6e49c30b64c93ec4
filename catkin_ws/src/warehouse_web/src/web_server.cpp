#include "warehouse_web/web_server.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

namespace warehouse_web
{
namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace
{
constexpr auto kReadTimeout = std::chrono::seconds(30);  // a request that trickles in longer is dropped (slowloris)
constexpr std::size_t kHeaderLimit = 8192;
constexpr std::size_t kWebSocketMessageMax = 4096;  // browsers send nothing but control frames
}  // namespace

class WebSocketSession;

struct WebServer::Impl : std::enable_shared_from_this<WebServer::Impl>
{
  Impl(const WebParams& p, WebBackend b, const StaticFiles& f) : params(p), backend(std::move(b)), files(f) {}

  WebParams params;
  std::string token;  ///< asked of every request; empty on loopback without one
  WebBackend backend;
  StaticFiles files;
  // Pointers, so that the destructor can end them in order: the acceptor and timer, then the context with the
  // handlers it still holds (and with them the sessions, which hold this Impl).
  std::unique_ptr<net::io_context> io = std::make_unique<net::io_context>();
  std::unique_ptr<tcp::acceptor> acceptor = std::make_unique<tcp::acceptor>(*io);
  std::unique_ptr<net::steady_timer> timer = std::make_unique<net::steady_timer>(*io);
  net::thread_pool actions{1};
  std::thread thread;
  std::atomic<std::size_t> connections{0};
  std::atomic<std::uint64_t> frames_sent{0};
  std::set<std::shared_ptr<WebSocketSession>> sockets;  ///< touched on the network thread only
  std::uint64_t sent_revision = ~std::uint64_t{0};
  std::shared_ptr<const std::string> last_frame;

  void accept();
  void tick();
};

/// One browser's WebSocket: frames go out one at a time; a frame that comes while one is on its way replaces any
/// waiting one, so a slow browser gets fewer frames instead of a growing queue.
class WebSocketSession : public std::enable_shared_from_this<WebSocketSession>
{
public:
  WebSocketSession(beast::tcp_stream&& stream, std::shared_ptr<WebServer::Impl> server)
    : ws_(std::move(stream)), server_(std::move(server))
  {
    ++server_->connections;
  }
  ~WebSocketSession() { --server_->connections; }

  void start(Request request)
  {
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kWebSocketMessageMax);
    ws_.text(true);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code error) { self->onAccept(error); });
  }

  void send(const std::shared_ptr<const std::string>& frame)
  {
    if (writing_)
    {
      waiting_ = frame;
      return;
    }
    write(frame);
  }

private:
  void onAccept(beast::error_code error)
  {
    if (error)
      return;
    server_->sockets.insert(shared_from_this());
    if (server_->last_frame)
      send(server_->last_frame);
    read();
  }

  void read()
  {
    ws_.async_read(buffer_,
                   [self = shared_from_this()](beast::error_code error, std::size_t)
                   {
                     self->buffer_.clear();
                     if (error)  // closed, or a message over the limit: the browser goes
                       self->server_->sockets.erase(self);
                     else
                       self->read();
                   });
  }

  void write(const std::shared_ptr<const std::string>& frame)
  {
    writing_ = true;
    current_ = frame;
    ws_.async_write(net::buffer(*current_),
                    [self = shared_from_this()](beast::error_code error, std::size_t)
                    {
                      self->writing_ = false;
                      if (error)
                      {
                        self->server_->sockets.erase(self);
                        return;
                      }
                      ++self->server_->frames_sent;
                      if (self->waiting_)
                        self->write(std::exchange(self->waiting_, nullptr));
                    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  std::shared_ptr<WebServer::Impl> server_;
  beast::flat_buffer buffer_;
  bool writing_ = false;
  std::shared_ptr<const std::string> current_, waiting_;
};

/// One HTTP connection: requests one after another (keep-alive); an upgrade to /ws hands the socket over.
class HttpSession : public std::enable_shared_from_this<HttpSession>
{
public:
  HttpSession(tcp::socket&& socket, std::shared_ptr<WebServer::Impl> server, bool refuse)
    : stream_(std::move(socket)), server_(std::move(server)), refuse_(refuse)
  {
    ++server_->connections;
  }
  ~HttpSession() { --server_->connections; }

  void read()
  {
    parser_.emplace();
    parser_->body_limit(static_cast<std::uint64_t>(server_->params.max_body_bytes));
    parser_->header_limit(kHeaderLimit);
    stream_.expires_after(kReadTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code error, std::size_t) { self->onRead(error); });
  }

private:
  void onRead(beast::error_code error)
  {
    if (error == http::error::end_of_stream || error == beast::error::timeout || error == net::error::eof)
      return close();
    if (error == http::error::body_limit)
      return write(errorResponse(http::status::payload_too_large,
                                 "the body is over " + std::to_string(server_->params.max_body_bytes) + " bytes", 11,
                                 false));
    if (error == http::error::header_limit)
      return write(errorResponse(http::status::request_header_fields_too_large, "the header is too large", 11, false));
    if (error)
      return write(errorResponse(http::status::bad_request, "not an HTTP request: " + error.message(), 11, false));
    Request request = parser_->release();
    if (refuse_)
      return write(
        errorResponse(http::status::service_unavailable,
                      "too many connections (max_clients " + std::to_string(server_->params.max_clients) + ")",
                      request.version(), false));
    if (!authorised(request, server_->token))
      return write(errorResponse(http::status::unauthorized,
                                 "this server listens beyond loopback: the token is needed (?token=...)",
                                 request.version(), request.keep_alive()));
    if (routeOf(targetPath(std::string(request.target()))) == Route::WebSocket && websocket::is_upgrade(request))
    {
      std::make_shared<WebSocketSession>(std::move(stream_), server_)->start(std::move(request));
      return;
    }
    if (!isAction(request))
      return write(handle(request, server_->backend, server_->files));
    // Actions wait for the planner: off the network thread, the answer posted back to it.
    stream_.expires_never();
    net::post(server_->actions,
              [self = shared_from_this(), request = std::move(request)]
              {
                Response response = handle(request, self->server_->backend, self->server_->files);
                net::post(self->stream_.get_executor(),
                          [self, response = std::move(response)]() mutable { self->write(std::move(response)); });
              });
  }

  void write(Response response)
  {
    response_ = std::make_shared<Response>(std::move(response));
    http::async_write(stream_, *response_,
                      [self = shared_from_this()](beast::error_code error, std::size_t)
                      {
                        if (error || !self->response_->keep_alive() || self->refuse_)
                          return self->close();
                        self->read();
                      });
  }

  void close()
  {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  std::shared_ptr<WebServer::Impl> server_;
  bool refuse_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<Response> response_;
};

void WebServer::Impl::accept()
{
  acceptor->async_accept(net::make_strand(*io),
                         [self = shared_from_this()](beast::error_code error, tcp::socket socket)
                         {
                           if (error == net::error::operation_aborted)
                             return;
                           if (!error)
                           {
                             const bool refuse =
                               self->connections.load() >= static_cast<std::size_t>(self->params.max_clients);
                             std::make_shared<HttpSession>(std::move(socket), self, refuse)->read();
                           }
                           self->accept();
                         });
}

void WebServer::Impl::tick()
{
  try
  {
    const std::uint64_t revision = backend.revision();
    if (revision != sent_revision)
    {
      last_frame = std::make_shared<const std::string>(backend.state_json());
      sent_revision = revision;
      for (const auto& socket : std::set<std::shared_ptr<WebSocketSession>>(sockets))
        socket->send(last_frame);
    }
  }
  catch (const std::exception&)  // the backend failed this once: the browsers keep the last frame, the beat goes on
  {
  }
  // On a fixed beat (a tick late does not delay the next), never in a burst to catch up.
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 / params.rate_hz));
  timer->expires_at(std::max(timer->expiry() + period, std::chrono::steady_clock::now()));
  timer->async_wait(
    [self = shared_from_this()](beast::error_code error)
    {
      if (!error)
        self->tick();
    });
}

WebServer::WebServer(const WebParams& params, WebBackend backend, const StaticFiles& files)
  : impl_(std::make_shared<Impl>(params, std::move(backend), files))
{
  impl_->token = params.token;
  const std::string where = params.address + ":" + std::to_string(params.port);
  beast::error_code error;
  const net::ip::address address =
    params.address == "localhost" ? net::ip::make_address("127.0.0.1") : net::ip::make_address(params.address, error);
  if (error)
    throw std::runtime_error(where + ": " + error.message());
  const tcp::endpoint endpoint{address, static_cast<unsigned short>(params.port)};
  tcp::acceptor& acceptor = *impl_->acceptor;
  acceptor.open(endpoint.protocol(), error);
  if (!error)
    acceptor.set_option(net::socket_base::reuse_address(true), error);
  if (!error)
    acceptor.bind(endpoint, error);
  if (!error)
    acceptor.listen(net::socket_base::max_listen_connections, error);
  if (error)
    throw std::runtime_error(where + ": cannot listen: " + error.message());
  port_ = acceptor.local_endpoint().port();
  impl_->accept();
  net::dispatch(*impl_->io, [impl = impl_] { impl->tick(); });
  impl_->thread = std::thread([impl = impl_] { impl->io->run(); });
}

WebServer::~WebServer()
{
  impl_->io->stop();
  impl_->thread.join();
  impl_->actions.join();  // a running action posts its answer to the stopped context, which drops it below
  impl_->sockets.clear();
  impl_->last_frame.reset();
  impl_->acceptor.reset();
  impl_->timer.reset();
  impl_->io.reset();  // destroys the handlers not run, and with them the sessions
}

unsigned short WebServer::port() const
{
  return port_;
}

std::string WebServer::url() const
{
  std::string host = impl_->params.address;
  if (host.find(':') != std::string::npos)
    host = "[" + host + "]";
  return "http://" + host + ":" + std::to_string(port()) + "/" + (impl_->token.empty() ? "" : "?token=" + impl_->token);
}

std::size_t WebServer::connections() const
{
  return impl_->connections.load();
}

std::uint64_t WebServer::framesSent() const
{
  return impl_->frames_sent.load();
}

}  // namespace warehouse_web
