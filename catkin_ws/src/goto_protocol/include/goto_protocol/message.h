#pragma once
/// The GoTo protocol's codec (goto_protocol/README.md): one message per line, `<seq> <TYPE> key=value ...`.
/// Nothing here throws on bad input or keeps state: parseLine and the fromMessage functions return
/// error texts, which the session sends back in an ERROR reply.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace goto_protocol
{
/// The protocol version this code speaks (CHALLENGE, HELLO and WELCOME `version=`). 2: the vehicle
/// proves its key in HELLO; a version-1 peer is refused.
constexpr std::uint64_t kGotoVersion = 2;
/// The protocol's line limit, newline included; receivers may be configured for more, never senders.
constexpr std::size_t kGotoMaxLineBytes = 4096;
/// Free texts (reasons, fault texts) are cut to this many bytes before percent-encoding.
constexpr std::size_t kGotoMaxTextBytes = 512;
/// Longest vehicle id, session id or fault code.
constexpr std::size_t kGotoMaxTokenBytes = 64;
/// Hex digits of a HELLO proof (an HMAC-SHA256).
constexpr std::size_t kGotoProofDigits = 64;

/// A lane-graph node id as carried on the wire (unsigned decimal).
using GotoNodeId = std::uint32_t;

/// A position in the map frame, metres.
struct GotoPoint
{
  double x = 0.0;
  double y = 0.0;
};

/// One message, untyped: what a line holds.
struct GotoMessage
{
  std::uint64_t seq = 0;  ///< 0: unsequenced (CHALLENGE, HELLO, WELCOME, REFUSED, ACK, HEARTBEAT, ERROR)
  std::string type;       ///< upper case, e.g. "GOTO"
  /// key=value pairs in line order; values as on the wire (texts percent-encoded).
  std::vector<std::pair<std::string, std::string>> fields;

  /// The wire value of key, or nullptr if absent.
  const std::string* find(const std::string& key) const;
  /// Sets key to a wire-safe value, replacing an earlier one; returns *this for chaining.
  GotoMessage& set(const std::string& key, const std::string& value);
};

/// The line for message, '\n' included. Does not validate: see checkMessage.
std::string encode(const GotoMessage& message);

/// Empty if message would encode to a line parseLine accepts, else what is wrong (size not checked).
std::string checkMessage(const GotoMessage& message);

/// Link messages (CHALLENGE, HELLO, WELCOME, REFUSED, ACK, HEARTBEAT, ERROR) carry seq 0 and are never
/// acknowledged; every other type is a data message, seq >= 1.
bool isLinkType(const std::string& type);
/// Empty if message's seq fits its type (section 4 of the protocol), else what is wrong. An ERROR
/// is never faulted for its seq: an ERROR is never answered with an ERROR.
std::string checkSeq(const GotoMessage& message);

/// What parseLine read.
struct ParseResult
{
  bool ok = false;       ///< message is complete and well-formed
  GotoMessage message;   ///< if !ok: seq and type as far as they could be read
  bool has_seq = false;  ///< the first token was a valid sequence number (in message.seq), even if !ok
  std::string error;     ///< why !ok
};

/// Parses one line, with or without its '\n' (a '\r' before it is dropped). Any bytes are safe to pass:
/// NUL, non-ASCII, huge numbers and empty lines give an error, never an exception.
/// @param max_bytes  the line limit, newline included
ParseResult parseLine(const std::string& line, std::size_t max_bytes = kGotoMaxLineBytes);

/// Unsigned decimal (digits only, no sign) that fits 64 bits.
bool parseUnsigned(const std::string& text, std::uint64_t& value);
/// A decimal number as strtod reads it in the C locale (no leading '+'); finite, or NaN for "nan".
bool parseNumber(const std::string& text, double& value);
/// value with at most `decimals` decimals, trailing zeros dropped ("1.5", "-2", "nan"); a value whose
/// fixed form would be longer than the protocol's 64 characters in the shortest exponent form ("1e+300").
std::string formatNumber(double value, int decimals);
/// `x1,y1;x2,y2;...`: at least one point, finite coordinates.
bool parsePolyline(const std::string& text, std::vector<GotoPoint>& points);
/// The `x1,y1;x2,y2` form of points, `decimals` decimals each.
std::string formatPolyline(const std::vector<GotoPoint>& points, int decimals = 3);
/// '%', space, control and non-ASCII bytes as %XX; the empty text stays empty.
std::string percentEncode(const std::string& text);
/// Inverse of percentEncode; false on a '%' not followed by two hex digits.
bool percentDecode(const std::string& text, std::string& decoded);
/// A vehicle id, session id or fault code: 1..64 of [A-Za-z0-9_.-].
bool isGotoToken(const std::string& text);

/// Reads typed fields of one message, keeping the first error ("GOTO: missing key 'node'").
/// Each read returns false on error; an absent optional key is no error and leaves value untouched.
class GotoFieldReader
{
public:
  /// message must outlive the reader.
  explicit GotoFieldReader(const GotoMessage& message) : message_(message) {}

  /// An unsigned 64-bit integer (seqs, acks).
  bool readUnsigned(const std::string& key, std::uint64_t& value, bool required = true);
  /// A node id (32 bits).
  bool readNode(const std::string& key, GotoNodeId& value, bool required = true);
  /// A finite number. @param allow_nan  also accept "nan" (GOTO yaw: any heading)
  bool readNumber(const std::string& key, double& value, bool allow_nan = false, bool required = true);
  /// An optional time: a finite number >= 0 (seconds on the sender's clock).
  bool readTime(const std::string& key, double& value);
  /// "1" or "0".
  bool readBool(const std::string& key, bool& value, bool required = true);
  /// An id (isGotoToken).
  bool readToken(const std::string& key, std::string& value, bool required = true);
  /// A percent-encoded free text, decoded.
  bool readText(const std::string& key, std::string& value, bool required = false);
  /// Exactly `digits` hex digits (nonces, proofs), as on the wire.
  bool readHex(const std::string& key, std::string& value, std::size_t digits, bool required = true);
  /// A polyline of at least one point.
  bool readPolyline(const std::string& key, std::vector<GotoPoint>& points, bool required = true);

  /// No read has failed.
  bool ok() const { return error_.empty(); }
  /// The first failure, "" if none.
  const std::string& error() const { return error_; }

private:
  /// The value of key; nullptr if absent (an error if required) or after an earlier error.
  const std::string* get(const std::string& key, bool required);
  bool fail(const std::string& key, const std::string& value, const std::string& what);

  const GotoMessage& message_;
  std::string error_;
};

// Typed messages, one struct per message type (goto_protocol/README.md section 3).

/// Scheduler -> vehicle, the first message of a connection: the nonce the HELLO's proof must cover.
struct ChallengeMessage
{
  std::uint64_t version = kGotoVersion;
  std::string nonce;  ///< 2 * kGotoNonceBytes hex digits, fresh for every connection
};

/// Vehicle -> scheduler, the answer to CHALLENGE.
struct HelloMessage
{
  std::uint64_t version = kGotoVersion;
  std::string vehicle;         ///< the id the scheduler knows this vehicle by
  std::string session;         ///< when resuming: the session id of the last WELCOME; else empty
  bool resume = false;         ///< last_seq present: the vehicle asks to resume its session
  std::uint64_t last_seq = 0;  ///< resume: the last scheduler seq the vehicle processed
  std::string proof;           ///< 64 hex digits: helloProof (auth.h); empty: none (refused)
};

/// Scheduler -> vehicle, the answer to an accepted HELLO.
struct WelcomeMessage
{
  std::uint64_t version = kGotoVersion;
  std::string session;         ///< the session's id; the vehicle quotes it to resume
  bool resume = false;         ///< the session resumes (else it is new: both sides number from 1)
  std::uint64_t last_seq = 0;  ///< resume: the last vehicle seq the scheduler processed (`resume=`)
};

/// Scheduler -> vehicle, the answer to a refused HELLO; the scheduler then closes.
struct RefusedMessage
{
  std::string reason;  ///< free text
};

/// Scheduler -> vehicle, the GOTO message: follow path (after the commands queued before it) and
/// report ARRIVED at its end.
struct MoveCommand
{
  GotoNodeId node = 0;  ///< the node the path leads to (or towards), echoed in ARRIVED
  double x = 0.0;       ///< where the path ends, m (its last point)
  double y = 0.0;
  double yaw = std::numeric_limits<double>::quiet_NaN();  ///< heading wanted at the end, rad; NaN: any
  std::vector<GotoPoint> path;                            ///< polyline of the granted arcs, at least one point
  bool stop = false;  ///< stop precisely at the end (a station), even if another GOTO follows
};

/// Scheduler -> vehicle: raise (up) or lower the lift; answered by LIFTED.
struct LiftCommand
{
  bool up = true;  ///< raise (true) or lower
};

/// Vehicle -> scheduler: reached the end of a GOTO's path.
/// A report's time when the vehicle does not send one.
constexpr double kNoTime = -1.0;

struct ArrivedReport
{
  std::uint64_t goto_seq = 0;  ///< seq of the GOTO
  GotoNodeId node = 0;
  double time = kNoTime;  ///< optional: when, on the vehicle's clock (a simulator's virtual time)
};

/// Vehicle -> scheduler: a LIFT finished (ok) or failed (reason).
struct LiftedReport
{
  std::uint64_t lift_seq = 0;  ///< seq of the LIFT
  bool ok = true;
  std::string reason;     ///< optional, free text
  double time = kNoTime;  ///< optional: when, on the vehicle's clock (a simulator's virtual time)
};

/// Vehicle -> scheduler: where it is.
struct PoseReport
{
  double x = 0.0;  ///< m, map frame
  double y = 0.0;
  double yaw = 0.0;  ///< rad
};

/// Vehicle -> scheduler: it stopped because of a fault.
struct FaultReport
{
  std::string code;  ///< a token, e.g. "obstacle", "estop", "lost"
  std::string text;  ///< optional, free text
};

/// Either side: every message with seq <= ack was processed (cumulative).
struct AckMessage
{
  std::uint64_t ack = 0;  ///< highest seq processed
};

/// Either side: the message with seq ref (0: unknown or unsequenced) was malformed or unexpected.
struct ErrorMessage
{
  std::uint64_t ref = 0;  ///< seq of the offending message, 0 if unknown or unsequenced
  std::string reason;     ///< free text
};

/// @name The message of a typed value (seq 0: GotoStream numbers data messages). Values are not
/// checked: see validateMessage.
/// @{
GotoMessage toMessage(const ChallengeMessage& challenge);
GotoMessage toMessage(const HelloMessage& hello);
GotoMessage toMessage(const WelcomeMessage& welcome);
GotoMessage toMessage(const RefusedMessage& refused);
GotoMessage toMessage(const MoveCommand& command);
GotoMessage toMessage(const LiftCommand& command);
GotoMessage toMessage(const ArrivedReport& report);
GotoMessage toMessage(const LiftedReport& report);
GotoMessage toMessage(const PoseReport& report);
GotoMessage toMessage(const FaultReport& report);
GotoMessage toMessage(const AckMessage& ack);
GotoMessage toMessage(const ErrorMessage& error);
/// `0 HEARTBEAT`.
GotoMessage makeHeartbeat();
/// @}

/// @name The typed value of a message: "" and the value set, or the error and the value untouched.
/// The type and the keys are checked, and the seq of link messages (0, see checkSeq); the seq of a
/// data message is the session's business. Unknown keys are ignored.
/// @{
std::string fromMessage(const GotoMessage& message, ChallengeMessage& challenge);
std::string fromMessage(const GotoMessage& message, HelloMessage& hello);
std::string fromMessage(const GotoMessage& message, WelcomeMessage& welcome);
std::string fromMessage(const GotoMessage& message, RefusedMessage& refused);
std::string fromMessage(const GotoMessage& message, MoveCommand& command);
std::string fromMessage(const GotoMessage& message, LiftCommand& command);
std::string fromMessage(const GotoMessage& message, ArrivedReport& report);
std::string fromMessage(const GotoMessage& message, LiftedReport& report);
std::string fromMessage(const GotoMessage& message, PoseReport& report);
std::string fromMessage(const GotoMessage& message, FaultReport& report);
std::string fromMessage(const GotoMessage& message, AckMessage& ack);
std::string fromMessage(const GotoMessage& message, ErrorMessage& error);
/// @}

/// "" if typed encodes to a message its receiver accepts (finite numbers, a path, valid ids), else why not.
template <typename T>
std::string validateMessage(const T& typed)
{
  T decoded;
  return fromMessage(toMessage(typed), decoded);
}

/// A sequenced (data) message, typed.
using GotoPayload = std::variant<MoveCommand, LiftCommand, ArrivedReport, LiftedReport, PoseReport, FaultReport>;

/// Decodes a data message a vehicle may send (ARRIVED, LIFTED, POSE, FAULT); "" or the error.
std::string decodeFromVehicle(const GotoMessage& message, GotoPayload& payload);
/// Decodes a data message the scheduler may send (GOTO, LIFT); "" or the error.
std::string decodeFromScheduler(const GotoMessage& message, GotoPayload& payload);

}  // namespace goto_protocol
