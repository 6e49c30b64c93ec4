#pragma once
/// The GoTo protocol state machine of one connection, either side, without sockets or clocks
/// (goto_protocol/README.md). The transport feeds it bytes and the time; it hands back the bytes to
/// write and the events to act on. What must survive a reconnect (sequence numbers, unacknowledged
/// messages, the session id) lives in a GotoStream the owner keeps per vehicle.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "goto_protocol/auth.h"
#include "goto_protocol/message.h"

namespace goto_protocol
{
/// Which end of the link a session is.
enum class GotoRole
{
  Scheduler,
  Vehicle
};

/// One line cut from the byte stream, without its '\n'.
struct GotoLine
{
  std::string text;        ///< if oversized: the first max_line_bytes - 1 bytes
  bool oversized = false;  ///< longer than the limit; the rest up to the next '\n' is discarded
};

/// Cuts a byte stream into lines, never holding more than max_line_bytes - 1 bytes of a partial line.
class GotoLineSplitter
{
public:
  /// @param max_line_bytes  longest line accepted, newline included (at least 2)
  explicit GotoLineSplitter(std::size_t max_line_bytes);

  /// Appends to lines every line completed by data; an oversized line is reported as soon as it
  /// overflows (once), and its remainder is skipped up to the next '\n'.
  void feed(const char* data, std::size_t size, std::vector<GotoLine>& lines);
  /// Bytes of the partial line held.
  std::size_t buffered() const { return partial_.size(); }

private:
  std::size_t max_content_;  ///< max_line_bytes - 1: the newline counts
  std::string partial_;
  bool discarding_ = false;  ///< inside the remainder of an oversized line
};

/// A sent data message kept until acknowledged.
struct GotoPending
{
  std::uint64_t seq = 0;  ///< its sequence number
  std::string line;       ///< encoded, '\n' included
};

/// Per-vehicle state that outlives connections: the numbering of both directions, the messages not
/// yet acknowledged, and the session id. The scheduler keeps one per vehicle, the vehicle one.
class GotoStream
{
public:
  /// @param max_unacked     push() refuses more unacknowledged messages than this
  /// @param max_line_bytes  push() refuses messages that encode longer than this
  /// @param epoch           scheduler side: prefix of the session ids this stream creates
  explicit GotoStream(std::size_t max_unacked = 256, std::size_t max_line_bytes = kGotoMaxLineBytes,
                      std::string epoch = "s");

  /// Numbers a data message and keeps it until acknowledged; its seq, or 0 (and *error) if the message
  /// is malformed, too long, or max_unacked are pending.
  std::uint64_t push(GotoMessage message, std::string* error = nullptr);
  /// The peer processed every message up to seq (cumulative).
  void acknowledge(std::uint64_t seq);
  /// Highest seq pushed (0: none).
  std::uint64_t lastSent() const { return next_seq_ - 1; }
  /// Highest peer seq processed (0: none).
  std::uint64_t lastProcessed() const { return last_processed_; }
  /// Records that the peer's message seq was processed (the session does, in order).
  void setLastProcessed(std::uint64_t seq) { last_processed_ = seq; }
  /// Pushed, not yet acknowledged, in seq order (seqs are consecutive).
  const std::deque<GotoPending>& unacked() const { return unacked_; }

  /// A WELCOME was exchanged: a reconnect may resume.
  bool welcomed() const { return welcomed_; }
  /// The current session's id (empty before the first WELCOME).
  const std::string& sessionId() const { return session_id_; }
  /// A connection's session is bound to this stream now (a second one is refused).
  bool attached() const { return attached_; }
  /// Set by the session that binds the stream, cleared by its close().
  void setAttached(bool attached) { attached_ = attached; }

  /// Forgets both directions: numbering restarts at 1, unacknowledged messages are dropped.
  void reset();
  /// Scheduler side, a new session: resets if there was one before, and returns the new session id.
  std::string startFreshSession();
  /// Vehicle side: the session id of a WELCOME.
  void adoptSession(const std::string& session_id);

private:
  std::size_t max_unacked_;
  std::size_t max_line_bytes_;
  std::string epoch_;
  std::uint64_t generation_ = 0;  ///< sessions started; makes session ids unique within the epoch
  std::uint64_t next_seq_ = 1;
  std::uint64_t last_processed_ = 0;
  std::deque<GotoPending> unacked_;
  std::string session_id_;
  bool welcomed_ = false;
  bool attached_ = false;
};

/// Something the owner of a session must act on.
struct GotoEvent
{
  enum class Kind
  {
    Established,  ///< WELCOME sent (scheduler) or received (vehicle); resumed says which kind
    Data,         ///< a new data message, validated: payload (never a duplicate)
    PeerError,    ///< the peer sent ERROR: seq = its ref, text = its reason
    Refused,      ///< vehicle side: REFUSED received, text = reason (a Closed event follows)
    Rejected,     ///< a received line was answered with ERROR: seq = the ref, text = the reason (for logs)
    Closed        ///< the session ended: text = why; the transport should close the connection
  };
  Kind kind = Kind::Closed;
  std::uint64_t seq = 0;         ///< Data: the message's seq; PeerError, Rejected: the ref
  GotoPayload payload;           ///< Data
  std::string text;              ///< PeerError, Refused, Rejected, Closed
  bool resumed = false;          ///< Established: the earlier session continues
  bool was_established = false;  ///< Closed: after Established (the vehicle was connected)
};

/// Timing and limits of a session.
struct GotoSessionConfig
{
  std::size_t max_line_bytes = kGotoMaxLineBytes;  ///< longest line accepted, newline included
  double heartbeat_period_s = 1.0;                 ///< HEARTBEAT after this long with nothing sent
  double heartbeat_timeout_s = 3.0;                ///< the session is lost after this long with no line received
};

/// One connection's protocol state machine. Time is passed in (seconds on any steady clock).
class GotoSession
{
public:
  enum class State
  {
    AwaitHello,      ///< scheduler side, CHALLENGE sent, before the vehicle's HELLO
    AwaitChallenge,  ///< vehicle side, connected, before the scheduler's CHALLENGE
    AwaitWelcome,    ///< vehicle side, HELLO sent
    Established,     ///< WELCOME exchanged: data flows
    Closed           ///< for good; a reconnect is a new GotoSession
  };

  /// Scheduler side: binds an authenticated HELLO to the vehicle's stream, or returns nullptr and sets
  /// the refusal reason. Version, proof, malformed HELLOs and a second session are checked by the
  /// session itself; the acceptor is only asked once the proof is good.
  using Acceptor = std::function<GotoStream*(const HelloMessage& hello, std::string& refusal)>;

  /// Scheduler side of a new connection: queues `CHALLENGE nonce=<nonce>`. nonce: fresh for this
  /// connection (makeGotoNonce), never used for another; fleet_key: what the vehicles' keys derive from.
  GotoSession(const GotoSessionConfig& config, const GotoKey& fleet_key, const std::string& nonce, Acceptor acceptor,
              double now);
  /// Vehicle side of a new connection: answers the CHALLENGE with a HELLO proven with vehicle_key,
  /// asking to resume if stream was welcomed. stream must outlive the session's use (close()
  /// detaches; the destructor does not touch it).
  GotoSession(const GotoSessionConfig& config, const std::string& vehicle, const GotoKey& vehicle_key,
              GotoStream& stream, double now);

  /// Handles received bytes: cuts lines (partial lines wait for the next call), replies, queues events.
  void receive(const char* data, std::size_t size, double now);
  /// receive() for a string of bytes.
  void receive(const std::string& bytes, double now) { receive(bytes.data(), bytes.size(), now); }
  /// Heartbeat due, heartbeat timeout.
  void tick(double now);
  /// Pushes a data message to the stream and, once established, queues it; its seq or 0 (*error).
  std::uint64_t send(const GotoMessage& message, double now, std::string* error = nullptr);
  /// Queues stream messages not yet sent on this connection (after the owner pushed to the stream).
  void pump(double now);
  /// The owner refused data message seq that this session handed it (e.g. a report for a command
  /// never sent): queues `ERROR ref=seq` (and a Rejected event). It stays processed and acknowledged.
  void reject(std::uint64_t seq, const std::string& reason);
  /// Scheduler side, before HELLO: queues REFUSED and closes (e.g. too many connections).
  void refuse(const std::string& reason);
  /// Ends the session (the connection is gone, or the owner gives up). Idempotent.
  void close(const std::string& reason);

  /// Bytes to write, in order; clears them.
  std::string takeOutput();
  /// There are bytes to write.
  bool hasOutput() const { return !output_.empty(); }
  /// Events since the last call, in order; clears them.
  std::vector<GotoEvent> takeEvents();

  /// Where the handshake is.
  State state() const { return state_; }
  /// WELCOME exchanged and not closed.
  bool established() const { return state_ == State::Established; }
  /// The session has ended; the transport should close the connection once the output is written.
  bool closed() const { return state_ == State::Closed; }
  /// Why it closed ("" while open).
  const std::string& closeReason() const { return close_reason_; }
  /// The vehicle's id (scheduler side: empty before HELLO).
  const std::string& vehicle() const { return vehicle_; }
  /// Which end this session is.
  GotoRole role() const { return role_; }
  /// The bound stream, or nullptr (scheduler side before HELLO, and after close).
  GotoStream* stream() const { return stream_; }

private:
  void handleLine(const GotoLine& line);
  void handleChallenge(const ParseResult& parsed);
  void handleHello(const ParseResult& parsed);
  /// Scheduler side: "" if hello's proof is this connection's, else why not.
  std::string checkProof(const HelloMessage& hello, const GotoMessage& message) const;
  void handleWelcome(const ParseResult& parsed);
  void handleEstablished(const ParseResult& parsed);
  void handleControl(const GotoMessage& message);
  /// A sequenced line: duplicate, gap, or the next one (then valid or not).
  void handleSequenced(std::uint64_t seq, const GotoMessage* message, const std::string& error);
  void queue(const GotoMessage& message);
  void queueError(std::uint64_t ref, const std::string& reason);
  void establish(bool resumed);
  void event(GotoEvent event) { events_.push_back(std::move(event)); }

  GotoRole role_;
  GotoSessionConfig config_;
  Acceptor acceptor_;
  GotoLineSplitter splitter_;
  GotoStream* stream_ = nullptr;
  State state_;
  std::string vehicle_;
  std::string close_reason_;
  GotoKey key_{};                ///< scheduler side: the fleet key; vehicle side: this vehicle's key
  std::string nonce_;            ///< scheduler side: this connection's CHALLENGE nonce
  bool asked_resume_ = false;    ///< vehicle side: the HELLO asked to resume
  std::uint64_t sent_upto_ = 0;  ///< highest stream seq queued on this connection
  double opened_;                ///< time the connection opened: the handshake's deadline runs from it
  double last_rx_;               ///< time of the last complete line received
  double last_tx_;               ///< time of the last line queued
  double now_;                   ///< time of the current call
  std::string output_;
  std::vector<GotoEvent> events_;
  std::vector<GotoLine> lines_;  ///< scratch for receive()
};

}  // namespace goto_protocol
