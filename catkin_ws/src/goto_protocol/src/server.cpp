#include "goto_protocol/server.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <deque>
#include <iterator>
#include <map>
#include <random>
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

/// One TCP connection and its session.
struct Connection : SocketBuffers
{
  explicit Connection(asio::io_context& io) : socket(io) {}

  std::uint64_t id = 0;
  tcp::socket socket;
  std::unique_ptr<GotoSession> session;
  std::string peer;  ///< "address:port", for notices
  bool read_in_flight = false;
  bool lingering = false;  ///< session closed: its last words drain, then shutdown, then EOF
  bool shut_down = false;
  bool dead = false;  ///< socket closed; dropped from the table at the end of poll()
  double linger_deadline = 0.0;
};

/// A handler callback to make once the network work of a poll() is done.
struct ServerEvent
{
  std::string who;  ///< vehicle id, or peer address before HELLO
  GotoEvent event;
};

/// Empty if the server can run with these, else "field: what is wrong".
std::string checkSetup(const GotoServerOptions& options)
{
  if (options.port < 0 || options.port > 65535)
    return "port: must be in 0..65535 (0: ephemeral)";
  if (!(options.heartbeat_timeout_s > 0.0))
    return "heartbeat_timeout_s: must be > 0";
  if (options.max_line_bytes < 64)
    return "max_line_bytes: must be >= 64";
  if (!(options.heartbeat_period_s > 0.0) || !(options.heartbeat_period_s < options.heartbeat_timeout_s))
    return "heartbeat_period_s: must be in (0, heartbeat_timeout_s)";
  if (options.max_output_bytes < options.max_line_bytes)
    return "max_output_bytes: must be >= max_line_bytes";
  if (options.max_unacked < 1)
    return "max_unacked: must be >= 1";
  if (options.max_connections < 1)
    return "max_connections: must be >= 1";
  if (!(options.close_linger_s >= 0.0))
    return "close_linger_s: must be >= 0";
  if (!options.session_epoch.empty() && !isGotoToken(options.session_epoch + "-18446744073709551615"))
    return "session_epoch: must be a short id (letters, digits, '_', '.', '-')";
  return "";
}

std::string randomEpoch()
{
  std::random_device device;
  const char* digits = "0123456789abcdef";
  std::string epoch;
  for (int i = 0; i < 8; ++i)
    epoch += digits[device() % 16];
  return epoch;
}

}  // namespace

class GotoServer::Impl
{
public:
  Impl(const GotoKey& fleet_key, GotoServerHandler& handler, const GotoServerOptions& options)
    : handler_(handler),
      fleet_key_(fleet_key),
      options_(options),
      max_line_bytes_(options.max_line_bytes),
      epoch_(options.session_epoch.empty() ? randomEpoch() : options.session_epoch),
      acceptor_(io_)
  {
    std::string problem = checkSetup(options);
    if (problem.empty() && isZeroKey(fleet_key))
      problem = "fleet_key: not set (all zero)";
    if (!problem.empty())
      throw std::invalid_argument("GoTo server: " + problem);
    session_config_.max_line_bytes = max_line_bytes_;
    session_config_.heartbeat_period_s = options.heartbeat_period_s;
    session_config_.heartbeat_timeout_s = options.heartbeat_timeout_s;

    const std::string where = options.address + ":" + std::to_string(options.port);
    error_code ec;
    const asio::ip::address address = asio::ip::make_address(options.address, ec);
    if (ec)
      throw std::runtime_error("GoTo server: bad address '" + options.address + "': " + ec.message());
    const tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec)
      acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec)
      acceptor_.bind(endpoint, ec);
    if (!ec)
      acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    if (ec)
      throw std::runtime_error("GoTo server: cannot listen on " + where + ": " + ec.message());
    port_ = acceptor_.local_endpoint(ec).port();
    startAccept();
  }

  ~Impl()
  {
    // Abort everything and let the aborted handlers run (they return at once), so that no handler
    // outlives this object holding a connection.
    stopping_ = true;
    error_code ec;
    acceptor_.close(ec);
    for (auto& entry : connections_)
      entry.second->socket.close(ec);
    io_.restart();
    io_.poll();
  }

  unsigned short port() const { return port_; }

  void poll(double now)
  {
    now_ = now;
    if (!accept_in_flight_)
      startAccept();
    runReadyHandlers(io_);
    for (auto& entry : connections_)
    {
      const std::shared_ptr<Connection>& connection = entry.second;
      if (connection->dead)
        continue;
      connection->session->tick(now);
      afterActivity(*connection);
      if (connection->lingering && now >= connection->linger_deadline)
        kill(*connection, "closing connection did not drain in time");
    }
    for (auto it = connections_.begin(); it != connections_.end();)
      it = it->second->dead ? connections_.erase(it) : std::next(it);
    dispatch();
  }

  template <typename Command>
  std::uint64_t send(const std::string& vehicle, const Command& command, std::string* error)
  {
    std::string problem = isGotoToken(vehicle) ? validateMessage(command) : "bad vehicle id '" + vehicle + "'";
    if (!problem.empty())
    {
      if (error != nullptr)
        *error = problem;
      return 0;
    }
    const GotoMessage message = toMessage(command);
    const auto live = live_.find(vehicle);
    if (live == live_.end())
      return stream(vehicle).push(message, error);
    Connection& connection = *connections_.at(live->second);
    const std::uint64_t seq = connection.session->send(message, now_, error);
    afterActivity(connection);
    return seq;
  }

  bool connected(const std::string& vehicle) const { return live_.count(vehicle) > 0; }

  std::size_t unacknowledged(const std::string& vehicle) const
  {
    const auto it = streams_.find(vehicle);
    return it == streams_.end() ? 0 : it->second.unacked().size();
  }

  std::uint64_t commandsSent(const std::string& vehicle) const
  {
    const auto it = streams_.find(vehicle);
    return it == streams_.end() ? 0 : it->second.lastSent();
  }

  bool outputPending() const
  {
    for (const auto& entry : connections_)
      if (!entry.second->dead && (entry.second->write_in_flight || !entry.second->pending.empty()))
        return true;
    return false;
  }

  std::size_t connectionCount() const
  {
    std::size_t open = 0;
    for (const auto& entry : connections_)
      open += entry.second->dead ? 0 : 1;
    return open;
  }

private:
  GotoStream& stream(const std::string& vehicle)
  {
    return streams_.try_emplace(vehicle, options_.max_unacked, max_line_bytes_, epoch_).first->second;
  }

  void startAccept()
  {
    if (stopping_ || !acceptor_.is_open())
      return;
    auto connection = std::make_shared<Connection>(io_);
    accept_in_flight_ = true;
    acceptor_.async_accept(connection->socket,
                           [this, connection](const error_code& ec)
                           {
                             accept_in_flight_ = false;
                             if (stopping_)
                               return;
                             if (ec)
                             {
                               // E.g. out of file descriptors: retried on the next poll(), not in a tight loop here.
                               if (ec != asio::error::operation_aborted)
                                 notice("", "accept failed: " + ec.message());
                               return;
                             }
                             accepted(connection);
                             startAccept();
                           });
  }

  void accepted(const std::shared_ptr<Connection>& connection)
  {
    error_code ec;
    connection->id = next_connection_id_++;
    const tcp::endpoint remote = connection->socket.remote_endpoint(ec);
    connection->peer = ec ? "unknown peer" : remote.address().to_string() + ":" + std::to_string(remote.port());
    connection->socket.set_option(tcp::no_delay(true), ec);
    // One nonce per connection, so that a HELLO recorded on one connection proves nothing on another.
    std::string nonce;
    std::string no_nonce;
    try
    {
      nonce = makeGotoNonce();
    }
    catch (const std::exception& e)
    {
      nonce.assign(2 * kGotoNonceBytes, '0');  // never checked: the connection is refused at once
      no_nonce = e.what();
    }
    connection->session = std::make_unique<GotoSession>(
      session_config_, fleet_key_, nonce,
      [this](const HelloMessage& hello, std::string& refusal) -> GotoStream*
      {
        if (!handler_.knownVehicle(hello.vehicle))
        {
          refusal = "unknown vehicle " + hello.vehicle;
          return nullptr;
        }
        return &stream(hello.vehicle);
      },
      now_);
    connections_[connection->id] = connection;
    if (!no_nonce.empty())
      connection->session->refuse("no challenge: " + no_nonce);
    else if (connectionCount() > options_.max_connections)
      connection->session->refuse("too many connections (" + std::to_string(options_.max_connections) + ")");
    afterActivity(*connection);
    startRead(connection);
  }

  void startRead(const std::shared_ptr<Connection>& connection)
  {
    if (connection->dead || connection->read_in_flight)
      return;
    connection->read_in_flight = true;
    connection->socket.async_read_some(asio::buffer(connection->read_buffer),
                                       [this, connection](const error_code& ec, std::size_t size)
                                       {
                                         connection->read_in_flight = false;
                                         if (stopping_ || connection->dead)
                                           return;
                                         if (ec)
                                         {
                                           kill(*connection, ec == asio::error::eof ? "connection closed by the vehicle"
                                                                                    : "read failed: " + ec.message());
                                           return;
                                         }
                                         // A lingering connection only drains what the peer still sends, up to its EOF.
                                         if (!connection->lingering)
                                         {
                                           connection->session->receive(connection->read_buffer.data(), size, now_);
                                           afterActivity(*connection);
                                         }
                                         startRead(connection);
                                       });
  }

  void startWrite(const std::shared_ptr<Connection>& connection)
  {
    if (connection->dead || connection->write_in_flight)
      return;
    if (!connection->beginWrite())
    {
      if (connection->lingering)
        shutDown(*connection);
      return;
    }
    asio::async_write(connection->socket, asio::buffer(connection->writing),
                      [this, connection](const error_code& ec, std::size_t /*size*/)
                      {
                        connection->write_in_flight = false;
                        if (stopping_ || connection->dead)
                          return;
                        connection->writing.clear();
                        if (ec)
                        {
                          kill(*connection, "write failed: " + ec.message());
                          return;
                        }
                        startWrite(connection);
                      });
  }

  /// After the session may have changed: its events to the queue, its output to the socket, its end
  /// to a lingering close.
  void afterActivity(Connection& connection)
  {
    if (connection.dead)
      return;
    collect(connection);
    connection.pending += connection.session->takeOutput();
    if (connection.unwrittenBytes() > options_.max_output_bytes)
    {
      // It is not reading; buffering more would only grow without bound.
      connection.pending.clear();
      kill(connection, "more than " + std::to_string(options_.max_output_bytes) +
                         " bytes of output pending (the vehicle is not reading)");
      return;
    }
    if (connection.session->closed() && !connection.lingering)
    {
      connection.lingering = true;
      connection.linger_deadline = now_ + options_.close_linger_s;
    }
    startWrite(connections_.at(connection.id));
  }

  /// The session's events into the queue for the handler.
  void collect(Connection& connection)
  {
    for (GotoEvent& event : connection.session->takeEvents())
    {
      const std::string& vehicle = connection.session->vehicle();
      if (event.kind == GotoEvent::Kind::Established)
        live_[vehicle] = connection.id;
      if (event.kind == GotoEvent::Kind::Closed && event.was_established)
      {
        const auto live = live_.find(vehicle);
        if (live != live_.end() && live->second == connection.id)
          live_.erase(live);
      }
      events_.push_back(ServerEvent{vehicle.empty() ? connection.peer : vehicle, std::move(event)});
    }
  }

  /// Half-closes once the last words are out; the peer's EOF (or the linger deadline) then kills.
  void shutDown(Connection& connection)
  {
    if (connection.shut_down)
      return;
    connection.shut_down = true;
    error_code ec;
    connection.socket.shutdown(tcp::socket::shutdown_send, ec);
  }

  void kill(Connection& connection, const std::string& reason)
  {
    if (connection.dead)
      return;
    connection.session->close(reason);
    collect(connection);
    connection.dead = true;
    error_code ec;
    connection.socket.close(ec);
  }

  void notice(const std::string& who, const std::string& text)
  {
    GotoEvent event;
    event.kind = GotoEvent::Kind::Rejected;
    event.text = text;
    events_.push_back(ServerEvent{who, std::move(event)});
  }

  void dispatch()
  {
    // Callbacks may send(), which may queue further events (a dropped connection): drain them all.
    while (!events_.empty())
    {
      ServerEvent next = std::move(events_.front());
      events_.pop_front();
      const GotoEvent& event = next.event;
      switch (event.kind)
      {
        case GotoEvent::Kind::Established:
          handler_.onConnected(next.who, event.resumed);
          break;
        case GotoEvent::Kind::Closed:
          if (event.was_established)
            handler_.onDisconnected(next.who, event.text);
          else
            handler_.onNotice(next.who, "connection closed: " + event.text);
          break;
        case GotoEvent::Kind::PeerError:
          handler_.onPeerError(next.who, event.seq, event.text);
          break;
        case GotoEvent::Kind::Rejected:
        case GotoEvent::Kind::Refused:
          handler_.onNotice(next.who, event.text);
          break;
        case GotoEvent::Kind::Data:
          dispatchData(next.who, event.seq, event.payload);
          break;
      }
    }
  }

  void dispatchData(const std::string& vehicle, std::uint64_t seq, const GotoPayload& payload)
  {
    std::string refusal;
    if (const auto* arrived = std::get_if<ArrivedReport>(&payload))
      refusal = handler_.onArrived(vehicle, *arrived);
    else if (const auto* lifted = std::get_if<LiftedReport>(&payload))
      refusal = handler_.onLifted(vehicle, *lifted);
    else if (const auto* pose = std::get_if<PoseReport>(&payload))
      handler_.onPose(vehicle, *pose);
    else if (const auto* fault = std::get_if<FaultReport>(&payload))
      handler_.onFault(vehicle, *fault);
    const auto live = live_.find(vehicle);
    if (refusal.empty() || live == live_.end())
      return;  // a vehicle gone since its report was read gets no answer: the report was processed
    Connection& connection = *connections_.at(live->second);
    connection.session->reject(seq, refusal);
    afterActivity(connection);
  }

  GotoServerHandler& handler_;
  GotoKey fleet_key_;
  GotoServerOptions options_;
  std::size_t max_line_bytes_;
  std::string epoch_;
  GotoSessionConfig session_config_;
  /// Declared before every socket: destroyed after them.
  asio::io_context io_;
  tcp::acceptor acceptor_;
  unsigned short port_ = 0;
  bool accept_in_flight_ = false;
  bool stopping_ = false;
  double now_ = 0.0;
  std::map<std::string, GotoStream> streams_;  ///< per vehicle, kept across connections
  std::map<std::uint64_t, std::shared_ptr<Connection>> connections_;
  std::map<std::string, std::uint64_t> live_;  ///< vehicle -> connection with an established session
  std::uint64_t next_connection_id_ = 1;
  std::deque<ServerEvent> events_;
};

GotoServer::GotoServer(const GotoKey& fleet_key, GotoServerHandler& handler, const GotoServerOptions& options)
  : impl_(std::make_unique<Impl>(fleet_key, handler, options))
{
}

GotoServer::~GotoServer() = default;

unsigned short GotoServer::port() const
{
  return impl_->port();
}

void GotoServer::poll(double now)
{
  impl_->poll(now);
}

std::uint64_t GotoServer::send(const std::string& vehicle, const MoveCommand& command, std::string* error)
{
  return impl_->send(vehicle, command, error);
}

std::uint64_t GotoServer::send(const std::string& vehicle, const LiftCommand& command, std::string* error)
{
  return impl_->send(vehicle, command, error);
}

bool GotoServer::connected(const std::string& vehicle) const
{
  return impl_->connected(vehicle);
}

std::size_t GotoServer::unacknowledged(const std::string& vehicle) const
{
  return impl_->unacknowledged(vehicle);
}

std::uint64_t GotoServer::commandsSent(const std::string& vehicle) const
{
  return impl_->commandsSent(vehicle);
}

bool GotoServer::outputPending() const
{
  return impl_->outputPending();
}

std::size_t GotoServer::connectionCount() const
{
  return impl_->connectionCount();
}

}  // namespace goto_protocol
