#pragma once
/// The vehicle's end of the GoTo link (goto_protocol/README.md): connects to the scheduler with back-off,
/// says HELLO, resumes after a reconnect, acknowledges and heartbeats; polled from one thread. Used by
/// goto_bridge and warehousim. Asio lives in the .cpp only.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "goto_protocol/auth.h"
#include "goto_protocol/message.h"

namespace goto_protocol
{
/// What a vehicle implements to hear from the scheduler. Every callback runs inside GotoClient::poll()
/// after its network work, and may call the client's send functions.
class GotoClientHandler
{
public:
  virtual ~GotoClientHandler() = default;

  /// A session started. resumed = false: a new session (first connect, or the scheduler forgot the
  /// old one): commands of an earlier session are void (stop, clear the queue), reports not yet
  /// acknowledged were dropped; report the pose afresh.
  virtual void onConnected(bool /*resumed*/) {}
  /// The session ended; the client reconnects by itself after its back-off.
  virtual void onDisconnected(const std::string& /*reason*/) {}
  /// The scheduler refused the HELLO; the client retries after its back-off.
  virtual void onRefused(const std::string& /*reason*/) {}
  /// A new GOTO (never a duplicate), to follow after the commands received before it; report ARRIVED
  /// quoting seq at the end of its path.
  virtual void onGoto(std::uint64_t /*seq*/, const MoveCommand& /*command*/) {}
  /// A new LIFT, to do once the commands before it are done; answer with LIFTED quoting seq.
  virtual void onLift(std::uint64_t /*seq*/, const LiftCommand& /*command*/) {}
  /// The scheduler sent ERROR about a message of ours.
  virtual void onPeerError(std::uint64_t /*ref*/, const std::string& /*reason*/) {}
  /// Worth a log line: connect failures, lines answered with ERROR.
  virtual void onNotice(const std::string& /*text*/) {}
};

/// Where to connect, and the link's timing and limits.
struct GotoClientOptions
{
  std::string vehicle_id;  ///< required: the id the scheduler knows this vehicle by
  /// required: this vehicle's key, which proves its HELLO (loadVehicleKey: its own key file, or
  /// derived from the fleet key file); all zero: not set
  GotoKey key{};
  std::string host = "127.0.0.1";    ///< scheduler address or host name
  int port = 7373;                   ///< scheduler GoTo port
  double heartbeat_period_s = 1.0;   ///< HEARTBEAT after this long with nothing sent
  double heartbeat_timeout_s = 3.0;  ///< the session is lost after this long with nothing received
  double reconnect_min_s = 0.5;      ///< first back-off after a failure; again after each session
  double reconnect_max_s = 8.0;      ///< the back-off doubles up to this
  double connect_timeout_s = 3.0;    ///< a connect attempt is abandoned after this long
  std::size_t max_line_bytes = kGotoMaxLineBytes;
  std::size_t max_output_bytes = 1 << 20;  ///< output pending beyond this drops the connection
  std::size_t max_unacked = 1024;          ///< reports kept for resending; send fails beyond

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// The GoTo client. Never blocks; never throws after construction.
class GotoClient
{
public:
  /// @throws std::invalid_argument if options.validate() finds a problem
  GotoClient(const GotoClientOptions& options, GotoClientHandler& handler);
  ~GotoClient();
  GotoClient(const GotoClient&) = delete;
  GotoClient& operator=(const GotoClient&) = delete;

  /// Runs ready network work, connects when the back-off is over, heartbeats and timeouts at now, then
  /// the handler's callbacks. now: seconds on a steady clock; the first call connects at once.
  void poll(double now);

  /// Reports reaching a GOTO's node. Queued while disconnected and resent until acknowledged; its seq,
  /// or 0 and *error (invalid, or too many unacknowledged).
  std::uint64_t sendArrived(const ArrivedReport& report, std::string* error = nullptr);
  /// Reports a LIFT's end, as sendArrived.
  std::uint64_t sendLifted(const LiftedReport& report, std::string* error = nullptr);
  /// Reports a fault, as sendArrived.
  std::uint64_t sendFault(const FaultReport& report, std::string* error = nullptr);
  /// Reports the pose: only while connected (a stale pose is not worth resending); else 0.
  std::uint64_t sendPose(const PoseReport& report, std::string* error = nullptr);

  /// Drops the connection, as if it broke; the client reconnects (and resumes) after the back-off.
  void disconnect(const std::string& reason);

  /// A session is established.
  bool connected() const;
  /// Reports sent and not yet acknowledged.
  std::size_t unacknowledged() const;
  /// Commands processed in the current session: the seq of the last (0: none).
  std::uint64_t commandsReceived() const;
  /// The back-off before the next attempt after a failure, s.
  double reconnectDelay() const;

private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace goto_protocol
