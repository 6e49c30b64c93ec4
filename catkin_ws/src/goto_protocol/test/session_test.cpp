#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "goto_protocol/session.h"

namespace goto_protocol
{
namespace
{
std::vector<std::string> splitLines(const std::string& bytes)
{
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < bytes.size())
  {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
    {
      lines.push_back(bytes.substr(pos));  // unterminated: a bug the tests would show
      break;
    }
    lines.push_back(bytes.substr(pos, end - pos));
    pos = end + 1;
  }
  return lines;
}

/// The fleet key of these tests; the scheduler sessions challenge with kNonce.
const GotoKey kFleetKey = {0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87, 0x98, 0xa9, 0xba,
                           0xcb, 0xdc, 0xed, 0xfe, 0x0f, 0x01, 0x12, 0x23, 0x34, 0x45, 0x56,
                           0x67, 0x78, 0x89, 0x9a, 0xab, 0xbc, 0xcd, 0xde, 0xef, 0xf0};
const std::string kNonce = "0123456789abcdef0123456789abcdef";
const std::string kChallenge = "0 CHALLENGE version=2 nonce=" + kNonce + "\n";

/// A HELLO line for vehicle, proven with the key of vehicle derived from fleet_key for nonce.
std::string hello(const std::string& vehicle, const std::string& session = "", const std::string& last_seq = "",
                  const std::string& nonce = kNonce, const GotoKey& fleet_key = kFleetKey)
{
  std::string line = "0 HELLO version=2 vehicle=" + vehicle;
  if (!session.empty())
    line += " session=" + session;
  if (!last_seq.empty())
    line += " last_seq=" + last_seq;
  return line + " proof=" + helloProof(deriveVehicleKey(fleet_key, vehicle), nonce, vehicle, session, last_seq) + "\n";
}

/// A vehicle side session for agv_1 that has received kChallenge: its HELLO is in its output.
std::unique_ptr<GotoSession> challengedVehicle(GotoStream& stream, double now)
{
  auto session =
    std::make_unique<GotoSession>(GotoSessionConfig(), "agv_1", deriveVehicleKey(kFleetKey, "agv_1"), stream, now);
  EXPECT_EQ(session->takeOutput(), "") << "a vehicle speaks only once challenged";
  session->receive(kChallenge, now);
  return session;
}

std::vector<GotoEvent> eventsOf(GotoSession& session, GotoEvent::Kind kind)
{
  std::vector<GotoEvent> found;
  for (GotoEvent& event : session.takeEvents())
    if (event.kind == kind)
      found.push_back(std::move(event));
  return found;
}

std::string gotoLine(std::uint64_t seq, GotoNodeId node)
{
  MoveCommand command;
  command.node = node;
  command.path = {{0, 0}, {1, 0}};
  GotoMessage message = toMessage(command);
  message.seq = seq;
  return encode(message);
}

/// The scheduler's side: one stream per known vehicle, as the server keeps them.
class Scheduler
{
public:
  GotoSessionConfig config;
  std::map<std::string, GotoStream> streams;
  std::set<std::string> known = {"agv_1", "agv_2"};

  /// A new connection; its CHALLENGE (with nonce) is taken from the output.
  std::unique_ptr<GotoSession> connect(double now, const std::string& nonce = kNonce)
  {
    auto session = std::make_unique<GotoSession>(
      config, kFleetKey, nonce,
      [this](const HelloMessage& hello, std::string& refusal) -> GotoStream*
      {
        if (known.count(hello.vehicle) == 0)
        {
          refusal = "unknown vehicle " + hello.vehicle;
          return nullptr;
        }
        return &streams.try_emplace(hello.vehicle, 256, config.max_line_bytes, "t").first->second;
      },
      now);
    EXPECT_EQ(session->takeOutput(), "0 CHALLENGE version=2 nonce=" + nonce + "\n");
    return session;
  }
};

/// A scheduler session established for agv_1, with its output and events cleared.
std::unique_ptr<GotoSession> established(Scheduler& scheduler, double now = 0.0)
{
  auto session = scheduler.connect(now);
  session->receive(hello("agv_1"), now);
  EXPECT_TRUE(session->established());
  session->takeOutput();
  session->takeEvents();
  return session;
}

/// Moves everything each side has written to the other, until both are quiet.
void exchange(GotoSession& a, GotoSession& b, double now)
{
  for (int round = 0; round < 10; ++round)
  {
    const std::string from_a = a.takeOutput();
    const std::string from_b = b.takeOutput();
    if (from_a.empty() && from_b.empty())
      return;
    b.receive(from_a, now);
    a.receive(from_b, now);
  }
}

void feed(GotoLineSplitter& splitter, const std::string& bytes, std::vector<GotoLine>& lines)
{
  splitter.feed(bytes.data(), bytes.size(), lines);
}

TEST(GotoLineSplitterTest, JoinsPartialLinesAndCutsOversizedOnes)
{
  GotoLineSplitter splitter(16);
  std::vector<GotoLine> lines;
  feed(splitter, "0 HEART", lines);
  EXPECT_TRUE(lines.empty());
  feed(splitter, "BEAT\r\n1 A\n2", lines);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "0 HEARTBEAT\r");
  EXPECT_EQ(lines[1].text, "1 A");
  EXPECT_EQ(splitter.buffered(), 1u);
  lines.clear();

  // 15 bytes + '\n' is the longest line; one more byte overflows, reported at once, once.
  feed(splitter, "2345678901234", lines);
  EXPECT_TRUE(lines.empty());
  feed(splitter, "5\n", lines);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].oversized);
  EXPECT_EQ(lines[0].text, "223456789012345");
  lines.clear();
  const std::string big(100, 'x');
  feed(splitter, big, lines);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].oversized);
  EXPECT_EQ(lines[0].text, std::string(15, 'x'));
  EXPECT_EQ(splitter.buffered(), 0u);
  feed(splitter, big, lines);
  feed(splitter, "yy\nok\n", lines);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].text, "ok");
  EXPECT_FALSE(lines[1].oversized);
}

TEST(GotoLineSplitterTest, ByteByByteEqualsAllAtOnce)
{
  const std::string bytes = "1 A k=v\n\n2 B\r\n" + std::string(40, 'z') + "\n3 C\n";
  GotoLineSplitter whole(32);
  GotoLineSplitter bytewise(32);
  std::vector<GotoLine> a;
  std::vector<GotoLine> b;
  whole.feed(bytes.data(), bytes.size(), a);
  for (char c : bytes)
    bytewise.feed(&c, 1, b);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_EQ(a[i].text, b[i].text);
    EXPECT_EQ(a[i].oversized, b[i].oversized);
  }
  EXPECT_TRUE(a[3].oversized);
  EXPECT_EQ(a[4].text, "3 C");
}

TEST(GotoStreamTest, NumbersKeepsAndReleases)
{
  GotoStream stream(2, 64, "e");
  std::string error;
  EXPECT_EQ(stream.push(toMessage(LiftCommand{true}), &error), 1u);
  EXPECT_EQ(stream.push(toMessage(LiftCommand{false}), &error), 2u);
  EXPECT_EQ(stream.push(toMessage(LiftCommand{true}), &error), 0u);
  EXPECT_NE(error.find("unacknowledged"), std::string::npos);
  stream.acknowledge(1);
  ASSERT_EQ(stream.unacked().size(), 1u);
  EXPECT_EQ(stream.unacked().front().line, "2 LIFT up=0\n");
  EXPECT_EQ(stream.push(GotoMessage{0, "X", {{"k", std::string(80, 'a')}}}, &error), 0u);
  EXPECT_NE(error.find("longer than"), std::string::npos);
  EXPECT_EQ(stream.push(GotoMessage{0, "X", {{"k", "a b"}}}, &error), 0u);
  EXPECT_EQ(stream.lastSent(), 2u);
  EXPECT_EQ(stream.startFreshSession(), "e-1");
  EXPECT_EQ(stream.unacked().size(), 1u) << "messages queued before the first session are kept";
  EXPECT_EQ(stream.startFreshSession(), "e-2");
  EXPECT_TRUE(stream.unacked().empty()) << "a later fresh session drops them";
  EXPECT_EQ(stream.push(toMessage(LiftCommand{true})), 1u);
}

TEST(GotoSessionTest, HandshakeWelcomesAKnownVehicle)
{
  Scheduler scheduler;
  auto session = scheduler.connect(0.0);
  EXPECT_EQ(session->state(), GotoSession::State::AwaitHello);
  const std::string line = hello("agv_1");
  session->receive(line.substr(0, line.size() - 1) + " future=1\r\n", 0.1);  // unknown keys are ignored
  EXPECT_TRUE(session->established());
  EXPECT_EQ(session->vehicle(), "agv_1");
  EXPECT_EQ(session->takeOutput(), "0 WELCOME version=2 session=t-1\n");
  const auto established = eventsOf(*session, GotoEvent::Kind::Established);
  ASSERT_EQ(established.size(), 1u);
  EXPECT_FALSE(established[0].resumed);
  EXPECT_TRUE(scheduler.streams.at("agv_1").attached());
}

TEST(GotoSessionTest, RefusesBadFirstMessages)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
    {hello("ghost"), "unknown vehicle ghost"},
    {"0 HELLO version=1 vehicle=agv_1\n", "unsupported version 1"},
    {"0 HELLO version=3 vehicle=agv_1\n", "unsupported version 3"},
    {"1 POSE x=1 y=2 yaw=0\n", "must be HELLO"},
    {"0 HELLO vehicle=agv_1\n", "missing key 'version'"},
    {"5 HELLO version=2 vehicle=agv_1\n", "link message: its seq must be 0"},
    {"0 HELLO version=2 vehicle=a/b\n", "'vehicle'"},
    {"0 HELLO version=2 vehicle=agv_1 proof=abc\n", "'proof'"},
    {"\x01\x02garbage\n", "malformed first message"},
    {std::string(5000, 'H') + "\n", "longer than"},
  };
  for (const auto& [bytes, reason] : cases)
  {
    Scheduler scheduler;
    auto session = scheduler.connect(0.0);
    session->receive(bytes + hello("agv_1"), 0.0);
    EXPECT_TRUE(session->closed()) << reason;
    const std::vector<std::string> lines = splitLines(session->takeOutput());
    ASSERT_EQ(lines.size(), 1u) << reason;
    EXPECT_EQ(lines[0].rfind("0 REFUSED reason=", 0), 0u);
    RefusedMessage refused;
    EXPECT_EQ(fromMessage(parseLine(lines[0]).message, refused), "");
    EXPECT_NE(refused.reason.find(reason), std::string::npos) << refused.reason;
    const auto closed = eventsOf(*session, GotoEvent::Kind::Closed);
    ASSERT_EQ(closed.size(), 1u);
    EXPECT_FALSE(closed[0].was_established);
  }
}

TEST(GotoSessionTest, RefusesASecondSessionUntilTheFirstCloses)
{
  Scheduler scheduler;
  auto first = established(scheduler);
  auto second = scheduler.connect(0.0);
  second->receive(hello("agv_1"), 0.0);
  EXPECT_TRUE(second->closed());
  EXPECT_NE(second->takeOutput().find("already%20has%20a%20session"), std::string::npos);
  EXPECT_TRUE(first->established());

  first->close("gone");
  auto third = scheduler.connect(0.0);
  third->receive(hello("agv_1", "t-1", "0"), 0.0);
  EXPECT_TRUE(third->established());
}

/// The reason of the REFUSED that session sent, "" if none.
std::string refusalOf(GotoSession& session)
{
  for (const std::string& line : splitLines(session.takeOutput()))
  {
    RefusedMessage refused;
    if (fromMessage(parseLine(line).message, refused).empty())
      return refused.reason;
  }
  return "";
}

TEST(GotoSessionTest, OnlyAProvenHelloGetsASession)
{
  GotoKey other_key = kFleetKey;
  other_key[0] ^= 1;
  const std::string agv_2_proof = helloProof(deriveVehicleKey(kFleetKey, "agv_2"), kNonce, "agv_1", "", "");
  const std::vector<std::pair<std::string, std::string>> impostors = {
    {"0 HELLO version=2 vehicle=agv_1\n", "authentication failed for vehicle agv_1: no proof"},
    {hello("agv_1", "", "", kNonce, other_key), "authentication failed for vehicle agv_1: wrong proof"},
    {"0 HELLO version=2 vehicle=agv_1 proof=" + agv_2_proof + "\n", "wrong proof"},    // agv_2's key
    {hello("agv_1", "", "", "ffffffffffffffffffffffffffffffff"), "wrong proof"},       // another nonce: a replay
    {"0 HELLO version=2 vehicle=ghost\n", "authentication failed for vehicle ghost"},  // before "unknown"
  };
  for (const auto& [line, reason] : impostors)
  {
    Scheduler scheduler;
    auto session = scheduler.connect(0.0);
    session->receive(line, 0.0);
    EXPECT_TRUE(session->closed()) << line;
    EXPECT_NE(refusalOf(*session).find(reason), std::string::npos) << line;
    EXPECT_TRUE(scheduler.streams.empty()) << "no stream is even created for " << line;
  }
  // The resume request is covered too: a proven fresh HELLO turned into a resume is refused.
  Scheduler scheduler;
  auto session = scheduler.connect(0.0);
  const std::string fresh = hello("agv_1");
  session->receive("0 HELLO version=2 vehicle=agv_1 session=t-1 last_seq=0" + fresh.substr(fresh.find(" proof=")), 0.0);
  EXPECT_NE(refusalOf(*session).find("wrong proof"), std::string::npos);
  // Upper-case hex is the same proof.
  auto upper = scheduler.connect(0.0);
  std::string shouted = hello("agv_1");
  for (std::size_t i = shouted.find("proof=") + 6; i < shouted.size(); ++i)
    shouted[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(shouted[i])));
  upper->receive(shouted, 0.0);
  EXPECT_TRUE(upper->established());
}

TEST(GotoSessionTest, ARecordedHelloIsRefusedOnAnotherConnection)
{
  Scheduler scheduler;
  auto first = scheduler.connect(0.0, kNonce);
  const std::string recorded = hello("agv_1");
  first->receive(recorded, 0.0);
  ASSERT_TRUE(first->established());
  first->close("gone");
  auto replay = scheduler.connect(1.0, "fedcba9876543210fedcba9876543210");
  replay->receive(recorded, 1.0);
  EXPECT_TRUE(replay->closed());
  EXPECT_NE(refusalOf(*replay).find("wrong proof"), std::string::npos);
  EXPECT_FALSE(scheduler.streams.at("agv_1").attached());
}

TEST(GotoSessionTest, AnImpostorNeitherTakesNorDisturbsTheSession)
{
  Scheduler scheduler;
  auto real = established(scheduler);
  GotoStream& stream = scheduler.streams.at("agv_1");
  ASSERT_NE(real->send(parseLine(gotoLine(0, 3)).message, 0.5), 0u);
  real->takeOutput();
  auto impostor = scheduler.connect(1.0);
  impostor->receive("0 HELLO version=2 vehicle=agv_1 session=t-1 last_seq=1\n", 1.0);
  // Refused for the proof, not for the session it would take: it learns nothing about agv_1.
  EXPECT_EQ(refusalOf(*impostor).find("already has a session"), std::string::npos);
  EXPECT_TRUE(impostor->closed());
  EXPECT_EQ(impostor->stream(), nullptr);
  EXPECT_TRUE(real->established());
  EXPECT_TRUE(stream.attached());
  EXPECT_EQ(stream.unacked().size(), 1u) << "the impostor's last_seq acknowledged nothing";
  EXPECT_EQ(real->send(parseLine(gotoLine(0, 4)).message, 1.5), 2u);
  EXPECT_EQ(real->takeOutput(), gotoLine(2, 4));
}

TEST(GotoSessionTest, AcknowledgesDataAndDropsDuplicates)
{
  Scheduler scheduler;
  auto session = established(scheduler);
  session->receive("1 POSE x=1 y=2 yaw=0.5\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ACK ack=1\n");
  auto data = eventsOf(*session, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(data[0].seq, 1u);
  EXPECT_DOUBLE_EQ(std::get<PoseReport>(data[0].payload).yaw, 0.5);

  session->receive("1 POSE x=1 y=2 yaw=0.5\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ACK ack=1\n");
  EXPECT_TRUE(eventsOf(*session, GotoEvent::Kind::Data).empty());

  session->receive("3 POSE x=1 y=2 yaw=0\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ERROR ref=3 reason=sequence%20gap:%20expected%20seq%202\n");
  EXPECT_TRUE(eventsOf(*session, GotoEvent::Kind::Data).empty());

  session->receive("2 ARRIVED goto=5 node=9\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ACK ack=2\n");
  data = eventsOf(*session, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(std::get<ArrivedReport>(data[0].payload).node, 9u);
  EXPECT_EQ(scheduler.streams.at("agv_1").lastProcessed(), 2u);
}

TEST(GotoSessionTest, InvalidSequencedMessagesAreAnsweredAndCounted)
{
  Scheduler scheduler;
  auto session = established(scheduler);
  // Bad value, unknown type, wrong direction, unparseable field: ERROR, then ACK, as processed.
  const std::vector<std::string> invalid = {"1 POSE x=abc y=2 yaw=0", "2 FROBNICATE a=b",
                                            "3 GOTO node=1 x=1 y=2 yaw=0 path=1,2", "4 POSE x"};
  std::uint64_t seq = 0;
  for (const std::string& line : invalid)
  {
    ++seq;
    session->receive(line + "\n", 1.0);
    const std::vector<std::string> lines = splitLines(session->takeOutput());
    ASSERT_EQ(lines.size(), 2u) << line;
    EXPECT_EQ(lines[0].rfind("0 ERROR ref=" + std::to_string(seq) + " reason=", 0), 0u) << lines[0];
    EXPECT_EQ(lines[1], "0 ACK ack=" + std::to_string(seq));
    EXPECT_TRUE(eventsOf(*session, GotoEvent::Kind::Data).empty());
  }
  session->receive("5 FAULT code=estop text=pressed%20twice\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ACK ack=5\n");
  const auto data = eventsOf(*session, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(std::get<FaultReport>(data[0].payload).text, "pressed twice");
}

TEST(GotoSessionTest, UnsequencedRulesAndNoErrorPingPong)
{
  Scheduler scheduler;
  auto session = established(scheduler);
  session->receive("5 HEARTBEAT\n", 1.0);
  EXPECT_NE(session->takeOutput().find("ERROR ref=5"), std::string::npos);
  session->receive("0 POSE x=1 y=2 yaw=0\n", 1.0);
  EXPECT_NE(session->takeOutput().find("needs%20a%20sequence%20number"), std::string::npos);
  session->receive(hello("agv_1"), 1.0);
  EXPECT_NE(session->takeOutput().find("unexpected%20HELLO"), std::string::npos);
  session->receive("0 HEARTBEAT\n\n   \r\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "");
  session->receive("3 ACK ack=0\n", 1.0);
  EXPECT_NE(session->takeOutput().find("ACK%20is%20a%20link%20message"), std::string::npos);

  session->receive("0 ERROR ref=3 reason=what%3F\n0 ERROR\n7 ERROR ref=x\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "") << "an ERROR is never answered with an ERROR";
  const auto errors = eventsOf(*session, GotoEvent::Kind::PeerError);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].seq, 3u);
  EXPECT_EQ(errors[0].text, "what?");
  EXPECT_TRUE(session->established());
}

TEST(GotoSessionTest, AcksReleaseUnackedMessages)
{
  Scheduler scheduler;
  auto session = established(scheduler);
  for (GotoNodeId node = 1; node <= 3; ++node)
    EXPECT_EQ(session->send(parseLine(gotoLine(0, node)).message, 1.0), node);
  EXPECT_EQ(session->takeOutput(), gotoLine(1, 1) + gotoLine(2, 2) + gotoLine(3, 3));
  const GotoStream& stream = scheduler.streams.at("agv_1");
  session->receive("0 ACK ack=2\n", 1.0);
  ASSERT_EQ(stream.unacked().size(), 1u);
  EXPECT_EQ(stream.unacked().front().seq, 3u);
  session->receive("0 ACK ack=9\n", 1.0);
  EXPECT_NE(session->takeOutput().find("never%20sent"), std::string::npos);
  EXPECT_EQ(stream.unacked().size(), 1u);
  session->receive("0 ACK ack=1\n0 ACK ack=3\n", 1.0);
  EXPECT_TRUE(stream.unacked().empty());
}

TEST(GotoSessionTest, OversizedLinesAreAnsweredWithoutLosingTheNumbering)
{
  Scheduler scheduler;
  scheduler.config.max_line_bytes = 128;
  auto session = established(scheduler);
  session->receive("1 POSE x=1 y=2 yaw=0 pad=" + std::string(500, 'p'), 1.0);
  std::vector<std::string> lines = splitLines(session->takeOutput());
  ASSERT_EQ(lines.size(), 2u) << "reported before its newline arrives";
  EXPECT_EQ(lines[0], "0 ERROR ref=1 reason=line%20longer%20than%20128%20bytes");
  EXPECT_EQ(lines[1], "0 ACK ack=1");
  session->receive(std::string(5000, 'p') + "\n2 POSE x=3 y=4 yaw=0\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ACK ack=2\n");
  const auto data = eventsOf(*session, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<PoseReport>(data[0].payload).x, 3.0);

  session->receive(std::string(300, '#') + "\n", 1.0);
  EXPECT_EQ(session->takeOutput(), "0 ERROR ref=0 reason=line%20longer%20than%20128%20bytes\n");
}

TEST(GotoSessionTest, PartialLinesAcrossReceives)
{
  Scheduler scheduler;
  auto session = scheduler.connect(0.0);
  const std::string bytes = hello("agv_2") + "1 POSE x=1 y=2 yaw=0\n2 LIFTED lift=4 ok=0 reason=jam\n";
  for (char c : bytes)
    session->receive(&c, 1, 0.5);
  EXPECT_EQ(session->takeOutput(), "0 WELCOME version=2 session=t-1\n0 ACK ack=1\n0 ACK ack=2\n");
  const auto data = eventsOf(*session, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(std::get<LiftedReport>(data[1].payload).reason, "jam");
}

TEST(GotoSessionTest, HeartbeatsAndTimeoutFollowTheGivenTime)
{
  Scheduler scheduler;
  auto session = established(scheduler, 10.0);
  session->tick(10.9);
  EXPECT_EQ(session->takeOutput(), "");
  session->tick(11.0);
  EXPECT_EQ(session->takeOutput(), "0 HEARTBEAT\n");
  session->tick(11.5);
  EXPECT_EQ(session->takeOutput(), "");
  session->receive("0 HEARTBEAT\n", 12.0);
  session->tick(14.99);
  EXPECT_FALSE(session->closed());
  session->tick(15.0);
  EXPECT_TRUE(session->closed());
  const auto closed = eventsOf(*session, GotoEvent::Kind::Closed);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_TRUE(closed[0].was_established);
  EXPECT_NE(closed[0].text.find("heartbeat timeout"), std::string::npos);
  EXPECT_FALSE(scheduler.streams.at("agv_1").attached());

  // No HELLO within the timeout: dropped too, and a trickle without newlines does not count.
  auto silent = scheduler.connect(0.0);
  silent->receive("0 HEL", 2.9);
  silent->tick(3.0);
  EXPECT_TRUE(silent->closed());
}

TEST(GotoSessionTest, BlankLinesDoNotHoldOffTheHandshakeDeadline)
{
  // Blank lines count as received (section 6), but only a HELLO completes the handshake: a peer
  // that sends nothing else is refused once the timeout has passed since it connected.
  Scheduler scheduler;
  auto idler = scheduler.connect(10.0);
  for (double t = 10.5; t < 12.9; t += 0.5)
  {
    idler->receive("\n  \r\n", t);
    idler->tick(t);
  }
  EXPECT_FALSE(idler->closed());
  idler->receive("\n", 12.9);
  idler->tick(13.0);
  ASSERT_TRUE(idler->closed());
  EXPECT_NE(idler->takeOutput().find("0 REFUSED reason=no%20HELLO%20within%203%20s"), std::string::npos);
  const auto closed = eventsOf(*idler, GotoEvent::Kind::Closed);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_FALSE(closed[0].was_established);

  // The vehicle side alike: a scheduler that sends blank lines only, before or after its
  // CHALLENGE, is given up (one that sends none at all is older than version 2).
  GotoStream stream;
  GotoSession vehicle(GotoSessionConfig(), "agv_1", deriveVehicleKey(kFleetKey, "agv_1"), stream, 0.0);
  vehicle.receive("\n", 2.0);
  vehicle.tick(3.0);
  EXPECT_TRUE(vehicle.closed());
  EXPECT_NE(vehicle.closeReason().find("no CHALLENGE"), std::string::npos);
  GotoStream challenged_stream;
  auto challenged = challengedVehicle(challenged_stream, 0.0);
  challenged->receive("\n", 2.0);
  challenged->tick(3.0);
  EXPECT_TRUE(challenged->closed());
  EXPECT_NE(challenged->closeReason().find("no answer to HELLO"), std::string::npos);

  // A session established in time is not affected: from then on blank lines keep it alive.
  auto in_time = scheduler.connect(20.0);
  in_time->receive(hello("agv_2"), 22.0);
  for (double t = 22.5; t < 30.0; t += 0.5)
  {
    in_time->receive("\n", t);
    in_time->tick(t);
  }
  EXPECT_TRUE(in_time->established());
}

/// A vehicle and the scheduler connected in memory, both streams kept across "reconnects".
class Link
{
public:
  Scheduler scheduler;
  GotoStream vehicle_stream{256, kGotoMaxLineBytes, ""};
  std::unique_ptr<GotoSession> to_vehicle;  ///< scheduler side
  std::unique_ptr<GotoSession> to_scheduler;

  /// Connects and exchanges the HELLO, the WELCOME and whatever follows.
  void connect(double now)
  {
    to_vehicle = scheduler.connect(now);
    to_scheduler = challengedVehicle(vehicle_stream, now);
    exchange(*to_scheduler, *to_vehicle, now);
  }
  void drop()
  {
    to_vehicle->close("dropped");
    to_scheduler->close("dropped");
    to_vehicle->takeOutput();
    to_scheduler->takeOutput();
  }
  GotoStream& schedulerStream() { return scheduler.streams.at("agv_1"); }
};

TEST(GotoSessionTest, ResumeResendsUnackedInOrderAndNothingTwice)
{
  Link link;
  link.connect(0.0);
  ASSERT_TRUE(link.to_vehicle->established());
  ASSERT_TRUE(link.to_scheduler->established());
  const std::string session_id = link.schedulerStream().sessionId();
  link.to_scheduler->takeEvents();

  // GOTO 1 reaches the vehicle, whose ACK is lost; GOTO 2 is lost on the way.
  link.to_vehicle->send(parseLine(gotoLine(0, 11)).message, 1.0);
  link.to_scheduler->receive(link.to_vehicle->takeOutput(), 1.0);
  EXPECT_EQ(eventsOf(*link.to_scheduler, GotoEvent::Kind::Data).size(), 1u);
  link.to_vehicle->send(parseLine(gotoLine(0, 12)).message, 1.0);
  // And the vehicle's ARRIVED 1 is processed by the scheduler; its ACK is lost.
  link.to_scheduler->send(toMessage(ArrivedReport{1, 11}), 1.0);
  link.to_vehicle->receive(link.to_scheduler->takeOutput(), 1.0);
  EXPECT_EQ(eventsOf(*link.to_vehicle, GotoEvent::Kind::Data).size(), 1u);
  link.to_scheduler->send(toMessage(ArrivedReport{2, 12}), 1.0);  // lost
  link.drop();

  link.to_vehicle = link.scheduler.connect(2.0);
  link.to_scheduler = challengedVehicle(link.vehicle_stream, 2.0);
  const std::string resume = link.to_scheduler->takeOutput();
  EXPECT_EQ(resume, hello("agv_1", session_id, "1"));
  link.to_vehicle->receive(resume, 2.0);
  EXPECT_EQ(link.to_vehicle->takeOutput(),
            "0 WELCOME version=2 session=" + session_id + " resume=1\n" + gotoLine(2, 12));
  const auto established = eventsOf(*link.to_vehicle, GotoEvent::Kind::Established);
  ASSERT_EQ(established.size(), 1u);
  EXPECT_TRUE(established[0].resumed);

  link.to_scheduler->receive("0 WELCOME version=2 session=" + session_id + " resume=1\n" + gotoLine(2, 12), 2.0);
  const std::vector<std::string> from_vehicle = splitLines(link.to_scheduler->takeOutput());
  ASSERT_EQ(from_vehicle.size(), 2u);
  EXPECT_EQ(from_vehicle[0], "2 ARRIVED goto=2 node=12") << "only the unprocessed report is resent";
  EXPECT_EQ(from_vehicle[1], "0 ACK ack=2");
  const auto goto_events = eventsOf(*link.to_scheduler, GotoEvent::Kind::Data);
  ASSERT_EQ(goto_events.size(), 1u);
  EXPECT_EQ(std::get<MoveCommand>(goto_events[0].payload).node, 12u);

  link.to_vehicle->receive(from_vehicle[0] + "\n" + from_vehicle[1] + "\n", 2.0);
  EXPECT_EQ(eventsOf(*link.to_vehicle, GotoEvent::Kind::Data).size(), 1u);
  exchange(*link.to_vehicle, *link.to_scheduler, 2.0);
  EXPECT_TRUE(link.schedulerStream().unacked().empty());
  EXPECT_TRUE(link.vehicle_stream.unacked().empty());
}

TEST(GotoSessionTest, ReportsQueuedBeforeTheFirstSessionAreSent)
{
  Link link;
  EXPECT_EQ(link.vehicle_stream.push(toMessage(FaultReport{"estop", ""})), 1u);
  link.connect(0.0);
  const auto data = eventsOf(*link.to_vehicle, GotoEvent::Kind::Data);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(std::get<FaultReport>(data[0].payload).code, "estop");
  EXPECT_TRUE(link.vehicle_stream.unacked().empty());
}

TEST(GotoSessionTest, AFreshHelloStartsANewSession)
{
  Link link;
  link.connect(0.0);
  link.to_vehicle->send(parseLine(gotoLine(0, 5)).message, 1.0);
  link.drop();
  ASSERT_EQ(link.schedulerStream().unacked().size(), 1u);

  // The vehicle restarted: it remembers nothing and numbers from 1 again.
  GotoStream restarted(256, kGotoMaxLineBytes, "");
  link.to_vehicle = link.scheduler.connect(2.0);
  auto vehicle = challengedVehicle(restarted, 2.0);
  link.to_vehicle->receive(vehicle->takeOutput(), 2.0);
  EXPECT_EQ(link.to_vehicle->takeOutput(), "0 WELCOME version=2 session=t-2\n");
  const auto established = eventsOf(*link.to_vehicle, GotoEvent::Kind::Established);
  ASSERT_EQ(established.size(), 1u);
  EXPECT_FALSE(established[0].resumed);
  EXPECT_TRUE(link.schedulerStream().unacked().empty()) << "the old session's GOTO is void";
  EXPECT_EQ(link.to_vehicle->send(parseLine(gotoLine(0, 6)).message, 2.0), 1u);
  link.to_vehicle->receive("1 POSE x=0 y=0 yaw=0\n", 2.0);
  EXPECT_EQ(eventsOf(*link.to_vehicle, GotoEvent::Kind::Data).size(), 1u);
}

TEST(GotoSessionTest, InconsistentResumeRequestsStartAfresh)
{
  for (const std::string& resume : {hello("agv_1", "t-1", "7"), hello("agv_1", "other", "0")})
  {
    Link link;
    link.connect(0.0);
    link.drop();
    link.to_vehicle = link.scheduler.connect(1.0);
    link.to_vehicle->receive(resume, 1.0);
    EXPECT_EQ(link.to_vehicle->takeOutput(), "0 WELCOME version=2 session=t-2\n") << resume;
  }
}

TEST(GotoSessionTest, VehicleForgetsWhenTheSchedulerRestarted)
{
  Link link;
  link.connect(0.0);
  link.to_scheduler->send(toMessage(ArrivedReport{1, 2}), 1.0);
  link.drop();
  ASSERT_EQ(link.vehicle_stream.unacked().size(), 1u);

  Scheduler fresh;  // a restarted scheduler: no streams
  auto to_vehicle = fresh.connect(2.0);
  link.to_scheduler = challengedVehicle(link.vehicle_stream, 2.0);
  exchange(*link.to_scheduler, *to_vehicle, 2.0);
  const auto established = eventsOf(*link.to_scheduler, GotoEvent::Kind::Established);
  ASSERT_EQ(established.size(), 1u);
  EXPECT_FALSE(established[0].resumed);
  EXPECT_TRUE(link.vehicle_stream.unacked().empty());
  EXPECT_EQ(link.to_scheduler->send(toMessage(PoseReport{}), 2.0), 1u);
}

TEST(GotoSessionTest, VehicleSideHandlesRefusalsAndBadAnswers)
{
  GotoStream stream;
  auto refused = challengedVehicle(stream, 0.0);
  EXPECT_EQ(refused->takeOutput(), hello("agv_1"));
  refused->receive("0 REFUSED reason=unknown%20vehicle\n", 0.1);
  EXPECT_TRUE(refused->closed());
  const auto refusals = eventsOf(*refused, GotoEvent::Kind::Refused);
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_EQ(refusals[0].text, "unknown vehicle");

  for (const std::string answer :
       {"1 GOTO node=1 x=0 y=0 yaw=0 path=0,0\n", "0 WELCOME version=2\n", "0 WELCOME version=3 session=a\n",
        "0 WELCOME version=2 session=a resume=0\n", "4 WELCOME version=2 session=a\n", "\xff\n"})
  {
    GotoStream fresh;
    auto session = challengedVehicle(fresh, 0.0);
    session->receive(answer, 0.1);
    EXPECT_TRUE(session->closed()) << answer;
  }
  // Before the CHALLENGE: anything else, or a CHALLENGE it cannot answer, ends the attempt unanswered.
  for (const std::string& first : std::vector<std::string>{
         "0 WELCOME version=2 session=a\n", "0 CHALLENGE version=1 nonce=" + kNonce + "\n", "0 CHALLENGE version=2\n",
         "0 CHALLENGE version=2 nonce=xyz\n", "3 CHALLENGE version=2 nonce=" + kNonce + "\n", "\xff\n"})
  {
    GotoStream fresh;
    GotoSession session(GotoSessionConfig(), "agv_1", deriveVehicleKey(kFleetKey, "agv_1"), fresh, 0.0);
    session.receive(first, 0.1);
    EXPECT_TRUE(session.closed()) << first;
    EXPECT_EQ(session.takeOutput(), "") << first;
  }
  // Refused before the handshake began (too many connections): heard as a refusal.
  GotoStream crowded_stream;
  GotoSession crowded(GotoSessionConfig(), "agv_1", deriveVehicleKey(kFleetKey, "agv_1"), crowded_stream, 0.0);
  crowded.receive(kChallenge + "0 REFUSED reason=too%20many%20connections\n", 0.1);
  EXPECT_TRUE(crowded.closed());
  EXPECT_EQ(eventsOf(crowded, GotoEvent::Kind::Refused).size(), 1u);
}

TEST(GotoSessionTest, RandomBytesKeepAnEstablishedSessionAlive)
{
  std::mt19937 random(42);
  Scheduler scheduler;
  scheduler.config.max_line_bytes = 200;
  auto session = established(scheduler);
  std::string output;
  for (int i = 0; i < 2000; ++i)
  {
    std::string chunk(random() % 400, '\0');
    for (char& c : chunk)
      c = random() % 8 == 0 ? '\n' : static_cast<char>(random() % 256);
    session->receive(chunk, 1.0);
    output += session->takeOutput();
    session->takeEvents();
  }
  EXPECT_TRUE(session->established());
  for (const std::string& line : splitLines(output))
  {
    const ParseResult parsed = parseLine(line);
    EXPECT_TRUE(parsed.ok) << line;
    EXPECT_TRUE(parsed.message.type == "ERROR" || parsed.message.type == "ACK") << line;
  }
  session->receive("\n1 POSE x=1 y=1 yaw=1\n", 1.0);
  EXPECT_NE(session->takeOutput().find("ACK ack=1"), std::string::npos);
}

}  // namespace
}  // namespace goto_protocol
