#pragma once
/// The scheduler's end of the GoTo link (README.md): a TCP server, one session per vehicle, polled
/// from one thread. Asio lives in the .cpp only.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "goto_protocol/auth.h"
#include "goto_protocol/message.h"

namespace goto_protocol
{
/// What the scheduler implements to hear from its vehicles. Every callback runs inside
/// GotoServer::poll(), after the network work of that call; callbacks other than knownVehicle may
/// call GotoServer::send().
class GotoServerHandler
{
public:
  virtual ~GotoServerHandler() = default;

  /// Whether a HELLO with this id is accepted. Called during network work: must not call the server.
  virtual bool knownVehicle(const std::string& vehicle) = 0;
  /// A session started. resumed = false: a new session; whatever was sent to this vehicle before and
  /// not acknowledged is dropped, so the scheduler should re-plan from the vehicle's next report.
  virtual void onConnected(const std::string& /*vehicle*/, bool /*resumed*/) {}
  /// The session ended (closed, dropped, heartbeat timeout, vehicle not reading). The vehicle is to be
  /// treated as stopped where it is, holding its resources; it may reconnect and resume.
  virtual void onDisconnected(const std::string& /*vehicle*/, const std::string& /*reason*/) {}
  /// A report: "" if the handler takes it in, else why not, which goes back to the vehicle as
  /// `ERROR ref=<the report's seq>` (e.g. an ARRIVED for a GOTO never sent, a time far off).
  virtual std::string onArrived(const std::string& /*vehicle*/, const ArrivedReport& /*report*/) { return ""; }
  /// As onArrived.
  virtual std::string onLifted(const std::string& /*vehicle*/, const LiftedReport& /*report*/) { return ""; }
  virtual void onPose(const std::string& /*vehicle*/, const PoseReport& /*report*/) {}
  virtual void onFault(const std::string& /*vehicle*/, const FaultReport& /*report*/) {}
  /// The vehicle sent ERROR about a message of ours (ref: its seq, 0 if unknown).
  virtual void onPeerError(const std::string& /*vehicle*/, std::uint64_t /*ref*/, const std::string& /*reason*/) {}
  /// Worth a log line: refused connections (a failed authentication names the vehicle claimed, and
  /// peer is then the address), lines answered with ERROR. peer: vehicle id or address.
  virtual void onNotice(const std::string& /*peer*/, const std::string& /*text*/) {}
};

/// Where the server listens, its timing and its limits.
struct GotoServerOptions
{
  std::string address = "127.0.0.1";               ///< address to listen on (loopback by default)
  int port = 7373;                                 ///< TCP port, 0..65535; 0: an ephemeral one (see GotoServer::port())
  double heartbeat_timeout_s = 3.0;                ///< a vehicle silent this long has lost its session
  std::size_t max_line_bytes = kGotoMaxLineBytes;  ///< longest line accepted, newline included
  double heartbeat_period_s = 1.0;                 ///< HEARTBEAT after this long with nothing sent
  std::size_t max_output_bytes = 1 << 20;          ///< per connection; a vehicle letting more pile up is dropped
  std::size_t max_unacked = 256;                   ///< per vehicle; send() fails beyond
  std::size_t max_connections = 64;                ///< further connections are REFUSED
  double close_linger_s = 1.0;                     ///< a closing connection's last words get this long to drain
  std::string session_epoch;                       ///< prefix of session ids; empty: random per server
};

/// The GoTo TCP server. Never blocks and never throws after construction: a malformed, oversized or
/// unknown message gets an ERROR reply and the session goes on; a slow or hostile peer is dropped.
class GotoServer
{
public:
  /// Listens on options.address:options.port. Every connection is challenged; only a HELLO proven
  /// with the vehicle's key derived from fleet_key (auth.h) gets a session, any other is REFUSED
  /// without touching that vehicle's session.
  /// @throws std::invalid_argument on invalid options or a zero fleet_key (naming the field)
  /// @throws std::runtime_error if it cannot listen (bad address, port in use)
  GotoServer(const GotoKey& fleet_key, GotoServerHandler& handler, const GotoServerOptions& options);
  ~GotoServer();
  GotoServer(const GotoServer&) = delete;
  GotoServer& operator=(const GotoServer&) = delete;

  /// The port listened on.
  unsigned short port() const;

  /// Runs ready network work (accepts, reads, writes), then heartbeats and timeouts at now, then the
  /// handler's callbacks. now: seconds on a steady clock, the same clock on every call.
  void poll(double now);

  /// Queues a GOTO for vehicle: sent now if it is connected, else when it reconnects, and resent after
  /// a reconnect until acknowledged. Its seq (quoted by ARRIVED), or 0 and *error if the command is
  /// invalid (e.g. empty path), too long for a line, or too many are unacknowledged.
  std::uint64_t send(const std::string& vehicle, const MoveCommand& command, std::string* error = nullptr);
  /// Queues a LIFT, as send(GOTO); its seq is quoted by LIFTED.
  std::uint64_t send(const std::string& vehicle, const LiftCommand& command, std::string* error = nullptr);

  /// The vehicle has a session now.
  bool connected(const std::string& vehicle) const;
  /// Messages sent to vehicle and not yet acknowledged.
  std::size_t unacknowledged(const std::string& vehicle) const;
  /// Commands numbered for vehicle in its current session (the seq of the last; 0: none), sent or
  /// queued: a vehicle that has processed that many has every one.
  std::uint64_t commandsSent(const std::string& vehicle) const;
  /// Open connections, with or without a session yet.
  std::size_t connectionCount() const;
  /// Some output is not yet handed to the operating system (a write under way, or queued behind one).
  bool outputPending() const;

private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace goto_protocol
