#include "goto_protocol/client.h"

#include <algorithm>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

#include "goto_protocol/session.h"
#include "socket_buffers.h"

namespace goto_protocol
{
namespace
{
namespace asio = boost::asio;
using boost::asio::ip::tcp;
using boost::system::error_code;

/// One connection attempt and, once connected, its socket's buffers. Handlers hold it, so a late
/// completion of an abandoned attempt finds it dead instead of touching the current one.
struct Link : SocketBuffers
{
  explicit Link(asio::io_context& io) : socket(io), resolver(io) {}

  tcp::socket socket;
  tcp::resolver resolver;
  bool dead = false;
};

std::uint64_t refuse(const std::string& problem, std::string* error)
{
  if (error != nullptr)
    *error = problem;
  return 0;
}

/// Cancels whatever the link is doing; its handlers then find it dead.
void abandon(Link& link)
{
  link.dead = true;
  error_code ec;
  link.resolver.cancel();
  link.socket.close(ec);
}

}  // namespace

std::string GotoClientOptions::validate() const
{
  if (!isGotoToken(vehicle_id))
    return "vehicle_id: must be 1..64 letters, digits, '_', '.', '-'";
  if (isZeroKey(key))
    return "key: not set (load it with loadVehicleKey)";
  if (host.empty())
    return "host: must not be empty";
  if (port < 1 || port > 65535)
    return "port: must be in 1..65535";
  if (!(heartbeat_period_s > 0.0))
    return "heartbeat_period_s: must be > 0";
  if (!(heartbeat_timeout_s > heartbeat_period_s))
    return "heartbeat_timeout_s: must be > heartbeat_period_s";
  if (!(reconnect_min_s > 0.0))
    return "reconnect_min_s: must be > 0";
  if (!(reconnect_max_s >= reconnect_min_s))
    return "reconnect_max_s: must be >= reconnect_min_s";
  if (!(connect_timeout_s > 0.0))
    return "connect_timeout_s: must be > 0";
  if (max_line_bytes < 64)
    return "max_line_bytes: must be >= 64";
  if (max_output_bytes < max_line_bytes)
    return "max_output_bytes: must be >= max_line_bytes";
  if (max_unacked < 1)
    return "max_unacked: must be >= 1";
  return "";
}

class GotoClient::Impl
{
public:
  Impl(const GotoClientOptions& options, GotoClientHandler& handler)
    : options_(options),
      handler_(handler),
      stream_(options.max_unacked, options.max_line_bytes, ""),
      backoff_(options.reconnect_min_s)
  {
    config_.max_line_bytes = options.max_line_bytes;
    config_.heartbeat_period_s = options.heartbeat_period_s;
    config_.heartbeat_timeout_s = options.heartbeat_timeout_s;
  }

  ~Impl()
  {
    stopping_ = true;
    if (link_)
      abandon(*link_);
    io_.restart();
    io_.poll();
  }

  void poll(double now)
  {
    now_ = now;
    runReadyHandlers(io_);
    if (!link_ && now >= next_attempt_)
      startConnect();
    else if (link_ && !session_ && now >= connect_deadline_)
      fail("connect to " + where() + " timed out");
    else if (session_)
    {
      session_->tick(now);
      afterActivity();
    }
    dispatch();
  }

  std::uint64_t sendData(const GotoMessage& message, bool queue_offline, std::string* error)
  {
    if (session_ && !session_->closed())
    {
      if (!queue_offline && !session_->established())
        return refuse("not connected", error);
      const std::uint64_t seq = session_->send(message, now_, error);
      afterActivity();
      return seq;
    }
    if (!queue_offline)
      return refuse("not connected", error);
    return stream_.push(message, error);
  }

  template <typename Report>
  std::uint64_t send(const Report& report, bool queue_offline, std::string* error)
  {
    const std::string problem = validateMessage(report);
    if (!problem.empty())
      return refuse(problem, error);
    return sendData(toMessage(report), queue_offline, error);
  }

  void disconnect(const std::string& reason)
  {
    if (link_)
      fail(reason);
  }

  bool connected() const { return session_ && session_->established(); }
  std::size_t unacknowledged() const { return stream_.unacked().size(); }
  std::uint64_t commandsReceived() const { return stream_.lastProcessed(); }
  double reconnectDelay() const { return backoff_; }

private:
  std::string where() const { return options_.host + ":" + std::to_string(options_.port); }

  void startConnect()
  {
    link_ = std::make_shared<Link>(io_);
    connect_deadline_ = now_ + options_.connect_timeout_s;
    const auto port = static_cast<unsigned short>(options_.port);
    error_code ec;
    const asio::ip::address address = asio::ip::make_address(options_.host, ec);
    auto link = link_;
    auto connected = [this, link](const error_code& error)
    {
      if (stopping_ || link->dead)
        return;
      if (error)
        fail("cannot connect to " + where() + ": " + error.message());
      else
        opened();
    };
    if (!ec)
    {
      link->socket.async_connect(tcp::endpoint(address, port), connected);
      return;
    }
    // A host name: resolving must not block poll(), so it is asynchronous too.
    link->resolver.async_resolve(options_.host, std::to_string(port),
                                 [this, link, connected](const error_code& error, tcp::resolver::results_type results)
                                 {
                                   if (stopping_ || link->dead)
                                     return;
                                   if (error)
                                   {
                                     fail("cannot resolve " + options_.host + ": " + error.message());
                                     return;
                                   }
                                   asio::async_connect(link->socket, results,
                                                       [connected](const error_code& e, const tcp::endpoint&)
                                                       { connected(e); });
                                 });
  }

  void opened()
  {
    error_code ec;
    link_->socket.set_option(tcp::no_delay(true), ec);
    session_ = std::make_unique<GotoSession>(config_, options_.vehicle_id, options_.key, stream_, now_);
    afterActivity();
    startRead();
  }

  void startRead()
  {
    auto link = link_;
    link->socket.async_read_some(
      asio::buffer(link->read_buffer),
      [this, link](const error_code& ec, std::size_t size)
      {
        if (stopping_ || link->dead)
          return;
        if (ec)
        {
          fail(ec == asio::error::eof ? "connection closed by the scheduler" : "read failed: " + ec.message());
          return;
        }
        session_->receive(link->read_buffer.data(), size, now_);
        afterActivity();
        if (!link->dead)
          startRead();
      });
  }

  void startWrite()
  {
    Link& link = *link_;
    if (!link.beginWrite())
      return;
    auto held = link_;
    asio::async_write(link.socket, asio::buffer(link.writing),
                      [this, held](const error_code& ec, std::size_t)
                      {
                        held->write_in_flight = false;
                        if (stopping_ || held->dead)
                          return;
                        held->writing.clear();
                        if (ec)
                        {
                          fail("write failed: " + ec.message());
                          return;
                        }
                        startWrite();
                      });
  }

  void afterActivity()
  {
    if (!session_)
      return;
    collect();
    link_->pending += session_->takeOutput();
    if (link_->unwrittenBytes() > options_.max_output_bytes)
    {
      fail("more than " + std::to_string(options_.max_output_bytes) + " bytes of output pending");
      return;
    }
    startWrite();
    if (session_->closed())
      fail(session_->closeReason());
  }

  void collect()
  {
    for (GotoEvent& event : session_->takeEvents())
    {
      if (event.kind == GotoEvent::Kind::Established)
        backoff_ = options_.reconnect_min_s;
      events_.push_back(std::move(event));
    }
  }

  /// Ends the attempt or the session and schedules the next attempt after the back-off.
  void fail(const std::string& reason)
  {
    if (!link_)
      return;
    if (session_)
    {
      session_->close(reason);
      collect();
      session_.reset();
    }
    else
    {
      GotoEvent event;
      event.kind = GotoEvent::Kind::Rejected;
      event.text = reason;
      events_.push_back(std::move(event));
    }
    abandon(*link_);
    link_.reset();
    next_attempt_ = now_ + backoff_;
    backoff_ = std::min(backoff_ * 2.0, options_.reconnect_max_s);
  }

  void dispatch()
  {
    while (!events_.empty())
    {
      GotoEvent event = std::move(events_.front());
      events_.pop_front();
      switch (event.kind)
      {
        case GotoEvent::Kind::Established:
          handler_.onConnected(event.resumed);
          break;
        case GotoEvent::Kind::Closed:
          if (event.was_established)
            handler_.onDisconnected(event.text);
          else
            handler_.onNotice("connection closed: " + event.text);
          break;
        case GotoEvent::Kind::Refused:
          handler_.onRefused(event.text);
          break;
        case GotoEvent::Kind::PeerError:
          handler_.onPeerError(event.seq, event.text);
          break;
        case GotoEvent::Kind::Rejected:
          handler_.onNotice(event.text);
          break;
        case GotoEvent::Kind::Data:
          if (const auto* command = std::get_if<MoveCommand>(&event.payload))
            handler_.onGoto(event.seq, *command);
          else if (const auto* lift = std::get_if<LiftCommand>(&event.payload))
            handler_.onLift(event.seq, *lift);
          break;
      }
    }
  }

  GotoClientOptions options_;
  GotoClientHandler& handler_;
  GotoSessionConfig config_;
  GotoStream stream_;  ///< outlives connections: what makes a reconnect resume
  /// Declared before the link and session that use it: destroyed after them.
  asio::io_context io_;
  std::shared_ptr<Link> link_;
  std::unique_ptr<GotoSession> session_;
  double now_ = 0.0;
  double next_attempt_ = -std::numeric_limits<double>::infinity();
  double connect_deadline_ = 0.0;
  double backoff_;
  bool stopping_ = false;
  std::deque<GotoEvent> events_;
};

GotoClient::GotoClient(const GotoClientOptions& options, GotoClientHandler& handler)
{
  const std::string problem = options.validate();
  if (!problem.empty())
    throw std::invalid_argument("GoTo client: " + problem);
  impl_ = std::make_unique<Impl>(options, handler);
}

GotoClient::~GotoClient() = default;

void GotoClient::poll(double now)
{
  impl_->poll(now);
}

std::uint64_t GotoClient::sendArrived(const ArrivedReport& report, std::string* error)
{
  return impl_->send(report, true, error);
}

std::uint64_t GotoClient::sendLifted(const LiftedReport& report, std::string* error)
{
  return impl_->send(report, true, error);
}

std::uint64_t GotoClient::sendFault(const FaultReport& report, std::string* error)
{
  return impl_->send(report, true, error);
}

std::uint64_t GotoClient::sendPose(const PoseReport& report, std::string* error)
{
  return impl_->send(report, false, error);
}

void GotoClient::disconnect(const std::string& reason)
{
  impl_->disconnect(reason);
}

bool GotoClient::connected() const
{
  return impl_->connected();
}

std::size_t GotoClient::unacknowledged() const
{
  return impl_->unacknowledged();
}

std::uint64_t GotoClient::commandsReceived() const
{
  return impl_->commandsReceived();
}

double GotoClient::reconnectDelay() const
{
  return impl_->reconnectDelay();
}

}  // namespace goto_protocol
