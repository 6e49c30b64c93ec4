#include "goto_protocol/session.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

namespace goto_protocol
{
namespace
{
bool isBlank(const std::string& text)
{
  for (char c : text)
    if (c != ' ' && c != '\r')
      return false;
  return true;
}

/// Highest seq the peer has acknowledged: what precedes the oldest unacknowledged message.
std::uint64_t lastAcknowledged(const GotoStream& stream)
{
  return stream.unacked().empty() ? stream.lastSent() : stream.unacked().front().seq - 1;
}

std::string seconds(double s)
{
  return formatNumber(s, 3) + " s";
}

}  // namespace

// ---- GotoLineSplitter

GotoLineSplitter::GotoLineSplitter(std::size_t max_line_bytes)
  : max_content_(std::max<std::size_t>(max_line_bytes, 2) - 1)
{
}

void GotoLineSplitter::feed(const char* data, std::size_t size, std::vector<GotoLine>& lines)
{
  std::size_t pos = 0;
  while (pos < size)
  {
    const auto* newline = static_cast<const char*>(std::memchr(data + pos, '\n', size - pos));
    const std::size_t end = newline != nullptr ? static_cast<std::size_t>(newline - data) : size;
    const std::size_t next = newline != nullptr ? end + 1 : size;
    if (discarding_)
    {
      discarding_ = newline == nullptr;
      pos = next;
      continue;
    }
    const std::size_t segment = end - pos;
    if (partial_.size() + segment > max_content_)
    {
      // Report at once, so the peer hears of it even if the newline never comes.
      partial_.append(data + pos, max_content_ - partial_.size());
      lines.push_back(GotoLine{std::move(partial_), true});
      partial_.clear();
      discarding_ = newline == nullptr;
      pos = next;
      continue;
    }
    partial_.append(data + pos, segment);
    if (newline != nullptr)
    {
      lines.push_back(GotoLine{std::move(partial_), false});
      partial_.clear();
    }
    pos = next;
  }
}

// ---- GotoStream

GotoStream::GotoStream(std::size_t max_unacked, std::size_t max_line_bytes, std::string epoch)
  : max_unacked_(max_unacked), max_line_bytes_(max_line_bytes), epoch_(std::move(epoch))
{
}

std::uint64_t GotoStream::push(GotoMessage message, std::string* error)
{
  std::string problem = checkMessage(message);
  if (problem.empty() && unacked_.size() >= max_unacked_)
    problem = std::to_string(unacked_.size()) + " messages are unacknowledged already";
  message.seq = next_seq_;
  std::string line = problem.empty() ? encode(message) : std::string();
  if (problem.empty() && line.size() > max_line_bytes_)
    problem = "message of " + std::to_string(line.size()) + " bytes is longer than the limit of " +
              std::to_string(max_line_bytes_);
  if (!problem.empty())
  {
    if (error != nullptr)
      *error = problem;
    return 0;
  }
  unacked_.push_back(GotoPending{next_seq_, std::move(line)});
  return next_seq_++;
}

void GotoStream::acknowledge(std::uint64_t seq)
{
  while (!unacked_.empty() && unacked_.front().seq <= seq)
    unacked_.pop_front();
}

void GotoStream::reset()
{
  next_seq_ = 1;
  last_processed_ = 0;
  unacked_.clear();
  session_id_.clear();
  welcomed_ = false;
}

std::string GotoStream::startFreshSession()
{
  // Messages queued before the very first session are kept: they were numbered from 1 for it.
  if (welcomed_)
    reset();
  ++generation_;
  session_id_ = epoch_ + "-" + std::to_string(generation_);
  welcomed_ = true;
  return session_id_;
}

void GotoStream::adoptSession(const std::string& session_id)
{
  session_id_ = session_id;
  welcomed_ = true;
}

// ---- GotoSession

GotoSession::GotoSession(const GotoSessionConfig& config, const GotoKey& fleet_key, const std::string& nonce,
                         Acceptor acceptor, double now)
  : role_(GotoRole::Scheduler),
    config_(config),
    acceptor_(std::move(acceptor)),
    splitter_(config.max_line_bytes),
    state_(State::AwaitHello),
    key_(fleet_key),
    nonce_(nonce),
    opened_(now),
    last_rx_(now),
    last_tx_(now),
    now_(now)
{
  queue(toMessage(ChallengeMessage{kGotoVersion, nonce}));
}

GotoSession::GotoSession(const GotoSessionConfig& config, const std::string& vehicle, const GotoKey& vehicle_key,
                         GotoStream& stream, double now)
  : role_(GotoRole::Vehicle),
    config_(config),
    splitter_(config.max_line_bytes),
    stream_(&stream),
    state_(State::AwaitChallenge),
    vehicle_(vehicle),
    key_(vehicle_key),
    opened_(now),
    last_rx_(now),
    last_tx_(now),
    now_(now)
{
  stream.setAttached(true);
}

void GotoSession::receive(const char* data, std::size_t size, double now)
{
  now_ = now;
  if (closed())
    return;
  lines_.clear();
  splitter_.feed(data, size, lines_);
  for (const GotoLine& line : lines_)
  {
    if (closed())
      break;
    handleLine(line);
  }
  pump(now);
}

void GotoSession::tick(double now)
{
  now_ = now;
  if (closed())
    return;
  if (now - last_rx_ >= config_.heartbeat_timeout_s)
  {
    close("nothing received for " + seconds(now - last_rx_) + " (heartbeat timeout)");
    return;
  }
  // Blank lines count as received, so they keep an established session alive; the handshake
  // itself must be done within the timeout of the opening whatever else arrives, or a peer that
  // only sends blank lines would hold a connection slot for ever.
  if (!established() && now - opened_ >= config_.heartbeat_timeout_s)
  {
    const std::string late = " within " + seconds(config_.heartbeat_timeout_s) + " of connecting";
    if (role_ == GotoRole::Scheduler)
      refuse("no HELLO" + late);
    else if (state_ == State::AwaitChallenge)
      close("no CHALLENGE" + late + " (a scheduler older than protocol version 2 sends none)");
    else
      close("no answer to HELLO" + late);
    return;
  }
  if (established() && now - last_tx_ >= config_.heartbeat_period_s)
    queue(makeHeartbeat());
}

std::uint64_t GotoSession::send(const GotoMessage& message, double now, std::string* error)
{
  now_ = now;
  if (stream_ == nullptr)
  {
    if (error != nullptr)
      *error = closed() ? "the session is closed" : "no vehicle has said HELLO yet";
    return 0;
  }
  const std::uint64_t seq = stream_->push(message, error);
  if (seq != 0)
    pump(now);
  return seq;
}

void GotoSession::pump(double now)
{
  now_ = now;
  if (!established() || stream_ == nullptr)
    return;
  const std::deque<GotoPending>& unacked = stream_->unacked();
  if (unacked.empty())
    return;
  // Seqs in the stream are consecutive, so the first message to send is found by arithmetic.
  const std::uint64_t first = unacked.front().seq;
  std::size_t index = sent_upto_ >= first ? static_cast<std::size_t>(sent_upto_ - first + 1) : 0;
  for (; index < unacked.size(); ++index)
  {
    output_ += unacked[index].line;
    sent_upto_ = unacked[index].seq;
    last_tx_ = now;
  }
}

void GotoSession::reject(std::uint64_t seq, const std::string& reason)
{
  if (established())
    queueError(seq, reason);
}

void GotoSession::refuse(const std::string& reason)
{
  if (closed())
    return;
  if (role_ == GotoRole::Scheduler)
    queue(toMessage(RefusedMessage{reason}));
  close("refused: " + reason);
}

void GotoSession::close(const std::string& reason)
{
  if (closed())
    return;
  GotoEvent closed_event;
  closed_event.kind = GotoEvent::Kind::Closed;
  closed_event.text = reason;
  closed_event.was_established = established();
  state_ = State::Closed;
  close_reason_ = reason;
  if (stream_ != nullptr)
    stream_->setAttached(false);
  stream_ = nullptr;
  event(std::move(closed_event));
}

std::string GotoSession::takeOutput()
{
  std::string output;
  output.swap(output_);
  return output;
}

std::vector<GotoEvent> GotoSession::takeEvents()
{
  std::vector<GotoEvent> events;
  events.swap(events_);
  return events;
}

void GotoSession::handleLine(const GotoLine& line)
{
  last_rx_ = now_;
  if (line.oversized)
  {
    const std::string reason = "line longer than " + std::to_string(config_.max_line_bytes) + " bytes";
    if (state_ == State::AwaitHello)
      refuse(reason);
    else if (state_ == State::AwaitChallenge || state_ == State::AwaitWelcome)
      close("the scheduler sent a " + reason);
    else
    {
      // The prefix usually holds the seq; using it keeps both sides' numbering in step.
      const ParseResult prefix = parseLine(line.text, std::numeric_limits<std::size_t>::max());
      if (prefix.message.type == "ERROR")
        event(GotoEvent{GotoEvent::Kind::PeerError, 0, {}, "oversized ERROR", false, false});
      else if (prefix.has_seq && prefix.message.seq > 0 && !isLinkType(prefix.message.type))
        handleSequenced(prefix.message.seq, nullptr, reason);
      else
        queueError(prefix.has_seq ? prefix.message.seq : 0, reason);
    }
    return;
  }
  if (isBlank(line.text))
    return;  // tolerated, so that a person can type at the link
  const ParseResult parsed = parseLine(line.text, config_.max_line_bytes);
  if (state_ == State::AwaitHello)
    handleHello(parsed);
  else if (state_ == State::AwaitChallenge)
    handleChallenge(parsed);
  else if (state_ == State::AwaitWelcome)
    handleWelcome(parsed);
  else
    handleEstablished(parsed);
}

void GotoSession::handleHello(const ParseResult& parsed)
{
  if (!parsed.ok)
  {
    refuse("malformed first message: " + parsed.error);
    return;
  }
  if (parsed.message.type != "HELLO")
  {
    refuse("the first message must be HELLO, not " + parsed.message.type);
    return;
  }
  HelloMessage hello;
  const std::string error = fromMessage(parsed.message, hello);
  if (!error.empty())
  {
    refuse(error);
    return;
  }
  if (hello.version != kGotoVersion)
  {
    refuse("unsupported version " + std::to_string(hello.version) + " (this scheduler speaks " +
           std::to_string(kGotoVersion) + ")");
    return;
  }
  // Authentication comes before anything about the vehicle (known? connected already?): a peer
  // without the key learns nothing, and no session, open or not, is touched by its HELLO.
  const std::string impostor = checkProof(hello, parsed.message);
  if (!impostor.empty())
  {
    refuse("authentication failed for vehicle " + hello.vehicle + ": " + impostor);
    return;
  }
  std::string refusal;
  GotoStream* stream = acceptor_ ? acceptor_(hello, refusal) : nullptr;
  if (stream == nullptr)
  {
    refuse(refusal.empty() ? "vehicle " + hello.vehicle + " is not accepted" : refusal);
    return;
  }
  if (stream->attached())
  {
    refuse("vehicle " + hello.vehicle + " already has a session");
    return;
  }
  vehicle_ = hello.vehicle;
  stream_ = stream;
  stream_->setAttached(true);

  // Resume only what is consistent with this side's record; anything else starts afresh, which the
  // owner hears as Established with resumed = false.
  const bool resume = hello.resume && stream->welcomed() &&
                      (hello.session.empty() || hello.session == stream->sessionId()) &&
                      hello.last_seq >= lastAcknowledged(*stream) && hello.last_seq <= stream->lastSent();
  WelcomeMessage welcome;
  if (resume)
  {
    stream->acknowledge(hello.last_seq);
    sent_upto_ = hello.last_seq;
    welcome.session = stream->sessionId();
    welcome.resume = true;
    welcome.last_seq = stream->lastProcessed();
  }
  else
  {
    welcome.session = stream->startFreshSession();
    sent_upto_ = 0;
  }
  queue(toMessage(welcome));
  establish(resume);
}

std::string GotoSession::checkProof(const HelloMessage& hello, const GotoMessage& message) const
{
  if (hello.proof.empty())
    return "no proof (version " + std::to_string(kGotoVersion) + " requires proof=, see goto_protocol/README.md)";
  // The proof covers the resume request as it is on the wire, so that it cannot be altered.
  const std::string* session = message.find("session");
  const std::string* last_seq = message.find("last_seq");
  const std::string expected = helloProof(deriveVehicleKey(key_, hello.vehicle), nonce_, hello.vehicle,
                                          session != nullptr ? *session : "", last_seq != nullptr ? *last_seq : "");
  if (!proofMatches(expected, hello.proof))
    return "wrong proof (another key, or not for this connection's nonce)";
  return "";
}

void GotoSession::handleChallenge(const ParseResult& parsed)
{
  if (!parsed.ok)
  {
    close("malformed first message from the scheduler: " + parsed.error);
    return;
  }
  if (parsed.message.type == "REFUSED")
  {
    handleWelcome(parsed);  // refused before the handshake began (e.g. too many connections)
    return;
  }
  if (parsed.message.type != "CHALLENGE")
  {
    close("expected CHALLENGE, got " + parsed.message.type);
    return;
  }
  ChallengeMessage challenge;
  const std::string error = fromMessage(parsed.message, challenge);
  if (!error.empty())
  {
    close("malformed CHALLENGE: " + error);
    return;
  }
  if (challenge.version != kGotoVersion)
  {
    close("the scheduler speaks version " + std::to_string(challenge.version));
    return;
  }
  HelloMessage hello;
  hello.vehicle = vehicle_;
  hello.resume = stream_->welcomed();
  if (hello.resume)
  {
    hello.session = stream_->sessionId();
    hello.last_seq = stream_->lastProcessed();
  }
  asked_resume_ = hello.resume;
  // Proven over exactly the values the HELLO carries, as the scheduler will read them.
  GotoMessage message = toMessage(hello);
  const std::string* session = message.find("session");
  const std::string* last_seq = message.find("last_seq");
  message.set("proof", helloProof(key_, challenge.nonce, vehicle_, session != nullptr ? *session : "",
                                  last_seq != nullptr ? *last_seq : ""));
  queue(message);
  state_ = State::AwaitWelcome;
}

void GotoSession::handleWelcome(const ParseResult& parsed)
{
  if (!parsed.ok)
  {
    close("malformed answer to HELLO: " + parsed.error);
    return;
  }
  if (parsed.message.type == "REFUSED")
  {
    RefusedMessage refused;
    if (!fromMessage(parsed.message, refused).empty())
      refused.reason = "(malformed REFUSED)";
    event(GotoEvent{GotoEvent::Kind::Refused, 0, {}, refused.reason, false, false});
    close("refused: " + refused.reason);
    return;
  }
  if (parsed.message.type != "WELCOME")
  {
    close("expected WELCOME, got " + parsed.message.type);
    return;
  }
  WelcomeMessage welcome;
  const std::string error = fromMessage(parsed.message, welcome);
  if (!error.empty())
  {
    close("malformed WELCOME: " + error);
    return;
  }
  if (welcome.version != kGotoVersion)
  {
    close("the scheduler speaks version " + std::to_string(welcome.version));
    return;
  }
  if (welcome.resume)
  {
    if (!asked_resume_ || welcome.session != stream_->sessionId() || welcome.last_seq > stream_->lastSent() ||
        welcome.last_seq < lastAcknowledged(*stream_))
    {
      // Both sides must agree on what was processed; forgetting makes the next HELLO a fresh one.
      stream_->reset();
      close("inconsistent WELCOME resume=" + std::to_string(welcome.last_seq));
      return;
    }
    stream_->acknowledge(welcome.last_seq);
    sent_upto_ = welcome.last_seq;
  }
  else
  {
    // A new session: if this side asked to resume, the scheduler has forgotten the old one (it
    // restarted), so what was pending belongs to nobody.
    if (asked_resume_)
      stream_->reset();
    stream_->adoptSession(welcome.session);
    sent_upto_ = 0;
  }
  establish(welcome.resume);
}

void GotoSession::handleEstablished(const ParseResult& parsed)
{
  const GotoMessage& message = parsed.message;
  if (!parsed.ok)
  {
    if (message.type == "ERROR")  // never answer an ERROR with an ERROR: no ping-pong
      event(GotoEvent{GotoEvent::Kind::PeerError, 0, {}, "malformed ERROR: " + parsed.error, false, false});
    else if (parsed.has_seq && message.seq > 0 && !isLinkType(message.type))
      handleSequenced(message.seq, nullptr, parsed.error);
    else
      queueError(parsed.has_seq ? message.seq : 0, parsed.error);
    return;
  }
  const std::string wrong_seq = checkSeq(message);
  if (!wrong_seq.empty())
    queueError(message.seq, wrong_seq);
  else if (isLinkType(message.type))
    handleControl(message);
  else
    handleSequenced(message.seq, &message, "");
}

void GotoSession::handleControl(const GotoMessage& message)
{
  if (message.type == "HEARTBEAT")
    return;  // receiving it is the point
  if (message.type == "ACK")
  {
    AckMessage ack;
    const std::string error = fromMessage(message, ack);
    if (!error.empty())
      queueError(0, error);
    else if (ack.ack > stream_->lastSent())
      queueError(0, "ACK of " + std::to_string(ack.ack) +
                      ", never sent (last sent: " + std::to_string(stream_->lastSent()) + ")");
    else
      stream_->acknowledge(ack.ack);
    return;
  }
  if (message.type == "ERROR")
  {
    ErrorMessage error;
    const std::string problem = fromMessage(message, error);
    if (!problem.empty())
      event(GotoEvent{GotoEvent::Kind::PeerError, 0, {}, "malformed ERROR: " + problem, false, false});
    else
      event(GotoEvent{GotoEvent::Kind::PeerError, error.ref, {}, error.reason, false, false});
    return;
  }
  queueError(0, "unexpected " + message.type + ": the session is established");
}

void GotoSession::handleSequenced(std::uint64_t seq, const GotoMessage* message, const std::string& error)
{
  const std::uint64_t last = stream_->lastProcessed();
  if (seq <= last)
  {
    // A resend of something processed (its ACK was lost): acknowledge again, do not act twice.
    queue(toMessage(AckMessage{seq}));
    return;
  }
  if (seq != last + 1)
  {
    queueError(seq, "sequence gap: expected seq " + std::to_string(last + 1));
    return;
  }
  stream_->setLastProcessed(seq);
  std::string problem = error;
  GotoPayload payload;
  if (problem.empty() && message != nullptr)
    problem =
      role_ == GotoRole::Scheduler ? decodeFromVehicle(*message, payload) : decodeFromScheduler(*message, payload);
  // An invalid message still counts as processed and is acknowledged: resending it cannot help.
  if (!problem.empty())
    queueError(seq, problem);
  queue(toMessage(AckMessage{seq}));
  if (problem.empty())
    event(GotoEvent{GotoEvent::Kind::Data, seq, std::move(payload), "", false, false});
}

void GotoSession::queue(const GotoMessage& message)
{
  output_ += encode(message);
  last_tx_ = now_;
}

void GotoSession::queueError(std::uint64_t ref, const std::string& reason)
{
  queue(toMessage(ErrorMessage{ref, reason}));
  event(GotoEvent{GotoEvent::Kind::Rejected, ref, {}, reason, false, false});
}

void GotoSession::establish(bool resumed)
{
  state_ = State::Established;
  event(GotoEvent{GotoEvent::Kind::Established, 0, {}, "", resumed, false});
  pump(now_);
}

}  // namespace goto_protocol
