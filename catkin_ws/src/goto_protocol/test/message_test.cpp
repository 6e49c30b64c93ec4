#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "goto_protocol/message.h"

namespace goto_protocol
{
namespace
{
/// Encodes typed, parses the line back and decodes it as T.
template <typename T>
T roundTrip(const T& typed)
{
  const std::string line = encode(toMessage(typed));
  const ParseResult parsed = parseLine(line);
  EXPECT_TRUE(parsed.ok) << line << ": " << parsed.error;
  T decoded;
  EXPECT_EQ(fromMessage(parsed.message, decoded), "") << line;
  return decoded;
}

std::string parseError(const std::string& line)
{
  const ParseResult parsed = parseLine(line);
  EXPECT_FALSE(parsed.ok) << "accepted: " << line;
  return parsed.error;
}

/// The error fromMessage gives for line, which must parse.
template <typename T>
std::string decodeError(const std::string& line)
{
  const ParseResult parsed = parseLine(line);
  EXPECT_TRUE(parsed.ok) << line << ": " << parsed.error;
  T decoded;
  return fromMessage(parsed.message, decoded);
}

TEST(GotoMessageTest, EncodesTheDocumentedForm)
{
  MoveCommand command;
  command.node = 17;
  command.x = 4.5;
  command.y = -2.25;
  command.path = {{0.0, 0.0}, {4.5, -2.25}};
  command.stop = true;
  GotoMessage message = toMessage(command);
  message.seq = 12;
  EXPECT_EQ(encode(message), "12 GOTO node=17 x=4.5 y=-2.25 yaw=nan path=0,0;4.5,-2.25 stop=1\n");
  EXPECT_EQ(encode(toMessage(AckMessage{12})), "0 ACK ack=12\n");
  EXPECT_EQ(encode(makeHeartbeat()), "0 HEARTBEAT\n");
  EXPECT_EQ(encode(toMessage(ErrorMessage{3, "bad x"})), "0 ERROR ref=3 reason=bad%20x\n");
}

TEST(GotoMessageTest, GotoRoundTrips)
{
  MoveCommand command;
  command.node = 4294967295u;
  command.x = 12.345;
  command.y = -0.5;
  command.yaw = 1.5708;
  command.path = {{1.0, 2.0}, {3.25, 4.5}, {12.345, -0.5}};
  const MoveCommand decoded = roundTrip(command);
  EXPECT_EQ(decoded.node, command.node);
  EXPECT_DOUBLE_EQ(decoded.x, 12.345);
  EXPECT_DOUBLE_EQ(decoded.y, -0.5);
  EXPECT_DOUBLE_EQ(decoded.yaw, 1.5708);
  ASSERT_EQ(decoded.path.size(), 3u);
  EXPECT_DOUBLE_EQ(decoded.path[1].x, 3.25);
  EXPECT_DOUBLE_EQ(decoded.path[1].y, 4.5);
  EXPECT_FALSE(decoded.stop);

  command.yaw = std::nan("");
  command.stop = true;
  const MoveCommand any_heading = roundTrip(command);
  EXPECT_TRUE(std::isnan(any_heading.yaw));
  EXPECT_TRUE(any_heading.stop);
}

TEST(GotoMessageTest, EveryTypedMessageRoundTrips)
{
  EXPECT_FALSE(roundTrip(LiftCommand{false}).up);
  EXPECT_TRUE(roundTrip(LiftCommand{true}).up);

  const ArrivedReport arrived = roundTrip(ArrivedReport{99, 7});
  EXPECT_EQ(arrived.goto_seq, 99u);
  EXPECT_EQ(arrived.node, 7u);

  const LiftedReport lifted = roundTrip(LiftedReport{5, false, "no pallet: 100% sure"});
  EXPECT_EQ(lifted.lift_seq, 5u);
  EXPECT_FALSE(lifted.ok);
  EXPECT_EQ(lifted.reason, "no pallet: 100% sure");
  EXPECT_EQ(roundTrip(LiftedReport{6, true, ""}).reason, "");

  const PoseReport pose = roundTrip(PoseReport{-1.25, 30.5, -3.1416});
  EXPECT_DOUBLE_EQ(pose.x, -1.25);
  EXPECT_DOUBLE_EQ(pose.y, 30.5);
  EXPECT_DOUBLE_EQ(pose.yaw, -3.1416);

  const FaultReport fault = roundTrip(FaultReport{"estop", "button\npressed\t\x01"});
  EXPECT_EQ(fault.code, "estop");
  EXPECT_EQ(fault.text, "button\npressed\t\x01");

  HelloMessage hello;
  hello.vehicle = "agv_1";
  const HelloMessage fresh = roundTrip(hello);
  EXPECT_EQ(fresh.vehicle, "agv_1");
  EXPECT_FALSE(fresh.resume);
  hello.resume = true;
  hello.session = "ab12-3";
  hello.last_seq = 41;
  const HelloMessage resuming = roundTrip(hello);
  EXPECT_TRUE(resuming.resume);
  EXPECT_EQ(resuming.session, "ab12-3");
  EXPECT_EQ(resuming.last_seq, 41u);

  WelcomeMessage welcome;
  welcome.session = "ab12-3";
  EXPECT_FALSE(roundTrip(welcome).resume);
  welcome.resume = true;
  welcome.last_seq = 0;
  const WelcomeMessage resumed = roundTrip(welcome);
  EXPECT_TRUE(resumed.resume);
  EXPECT_EQ(resumed.last_seq, 0u);

  EXPECT_EQ(roundTrip(RefusedMessage{"unknown vehicle x"}).reason, "unknown vehicle x");
  EXPECT_EQ(roundTrip(RefusedMessage{""}).reason, "unspecified");
  EXPECT_EQ(roundTrip(AckMessage{18446744073709551615ull}).ack, 18446744073709551615ull);
  const ErrorMessage error = roundTrip(ErrorMessage{8, "x=abc is not a number"});
  EXPECT_EQ(error.ref, 8u);
  EXPECT_EQ(error.reason, "x=abc is not a number");
}

TEST(GotoMessageTest, LongTextsAreCut)
{
  const FaultReport fault = roundTrip(FaultReport{"lost", std::string(5000, ' ')});
  EXPECT_EQ(fault.text.size(), kGotoMaxTextBytes);
  EXPECT_LE(encode(toMessage(FaultReport{"lost", std::string(5000, '\xff')})).size(), kGotoMaxLineBytes);
}

TEST(GotoMessageTest, ParsesToleratedForms)
{
  for (const std::string line :
       {"3 POSE x=1 y=2 yaw=0", "3 POSE x=1 y=2 yaw=0\n", "3 POSE x=1 y=2 yaw=0\r\n", "  3   POSE x=1  y=2 yaw=0  "})
  {
    const ParseResult parsed = parseLine(line);
    ASSERT_TRUE(parsed.ok) << line << ": " << parsed.error;
    EXPECT_EQ(parsed.message.seq, 3u);
    EXPECT_EQ(parsed.message.type, "POSE");
    ASSERT_EQ(parsed.message.fields.size(), 3u);
    EXPECT_EQ(*parsed.message.find("y"), "2");
  }
  // Values may hold '=' (split at the first one); unknown keys are kept, and ignored by fromMessage.
  const ParseResult parsed = parseLine("1 FAULT code=x text=a=b future_key=1");
  ASSERT_TRUE(parsed.ok) << parsed.error;
  EXPECT_EQ(*parsed.message.find("text"), "a=b");
  FaultReport fault;
  EXPECT_EQ(fromMessage(parsed.message, fault), "");
  EXPECT_EQ(fault.text, "a=b");
}

TEST(GotoMessageTest, RejectsEveryMalformedLine)
{
  EXPECT_EQ(parseError(""), "empty line");
  EXPECT_EQ(parseError("    "), "empty line");
  EXPECT_EQ(parseError("\r\n"), "empty line");
  EXPECT_NE(parseError("abc HELLO").find("bad sequence number"), std::string::npos);
  EXPECT_NE(parseError("-1 HELLO").find("bad sequence number"), std::string::npos);
  EXPECT_NE(parseError("+1 HELLO").find("bad sequence number"), std::string::npos);
  EXPECT_NE(parseError("18446744073709551616 HEARTBEAT").find("bad sequence number"), std::string::npos);
  EXPECT_NE(parseError(std::string(3000, '9') + " HEARTBEAT").find("bad sequence number"), std::string::npos);
  EXPECT_NE(parseError("1").find("missing message type"), std::string::npos);
  EXPECT_NE(parseError("1 hello").find("bad message type"), std::string::npos);
  EXPECT_NE(parseError("1 9ABC").find("bad message type"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO node").find("not key=value"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO =5").find("bad key"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO Node=5").find("bad key"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO node=").find("empty value"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO node=1 node=2").find("duplicate key"), std::string::npos);
  EXPECT_NE(parseError("1 GOTO\tnode=1").find("0x09"), std::string::npos);
  EXPECT_NE(parseError(std::string("1 GOTO node=\0", 13)).find("0x00"), std::string::npos);
  EXPECT_NE(parseError("1 FAULT code=caf\xC3\xA9").find("0xC3"), std::string::npos);
  EXPECT_NE(parseError("1 X\n\n").find("0x0A"), std::string::npos);
  EXPECT_NE(parseError("1 X\rY").find("0x0D"), std::string::npos);

  // The limit counts the newline: 4095 bytes + '\n' fit, 4096 do not.
  const std::string longest = "1 X k=" + std::string(kGotoMaxLineBytes - 7, 'a');
  EXPECT_TRUE(parseLine(longest).ok);
  EXPECT_TRUE(parseLine(longest + "\n").ok);
  EXPECT_NE(parseError(longest + "a").find("longer than the limit"), std::string::npos);
  EXPECT_NE(parseError(longest + "\r\n").find("longer than the limit"), std::string::npos);
}

TEST(GotoMessageTest, KeepsTheSeqOfAMalformedLine)
{
  const ParseResult parsed = parseLine("7 POSE x");
  EXPECT_FALSE(parsed.ok);
  EXPECT_TRUE(parsed.has_seq);
  EXPECT_EQ(parsed.message.seq, 7u);
  EXPECT_EQ(parsed.message.type, "POSE");
  EXPECT_FALSE(parseLine("x POSE").has_seq);
}

TEST(GotoMessageTest, RejectsBadFieldValues)
{
  EXPECT_EQ(decodeError<MoveCommand>("1 GOTO x=1 y=2 yaw=0 path=1,2"), "GOTO: missing key 'node'");
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=abc y=2 yaw=0 path=1,2").find("'x'"), std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=inf y=2 yaw=0 path=1,2").find("'x'"), std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=nan y=2 yaw=0 path=1,2").find("'x'"), std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=1e999 y=2 yaw=0 path=1,2").find("'x'"), std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=0x10 y=2 yaw=0 path=1,2").find("'x'"), std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=4294967296 x=1 y=2 yaw=0 path=1,2").find("'node'"),
            std::string::npos);
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=-1 x=1 y=2 yaw=0 path=1,2").find("'node'"), std::string::npos);
  for (const std::string path : {"1,2;", ";1,2", "1;2", "1,2,3", "1,2;;3,4", "a,b", "1,nan", ",", "1,2;3"})
    EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=1 y=2 yaw=0 path=" + path).find("'path'"), std::string::npos)
      << path;
  EXPECT_NE(decodeError<MoveCommand>("1 GOTO node=1 x=1 y=2 yaw=0 path=1,2 stop=2").find("'stop'"), std::string::npos);
  EXPECT_EQ(decodeError<MoveCommand>("1 GOTO node=1 x=1e3 y=.5 yaw=-0 path=1,2;-3.5e-1,4"), "");
  EXPECT_NE(decodeError<LiftedReport>("1 LIFTED lift=1 ok=yes").find("'ok'"), std::string::npos);
  EXPECT_NE(decodeError<LiftedReport>("1 LIFTED lift=1 ok=1 reason=%G1").find("'reason'"), std::string::npos);
  EXPECT_NE(decodeError<LiftedReport>("1 LIFTED lift=1 ok=1 reason=ab%4").find("'reason'"), std::string::npos);
  EXPECT_NE(decodeError<LiftedReport>("1 LIFTED lift=1 ok=1 time=-1").find("'time'"), std::string::npos);
  EXPECT_NE(decodeError<ArrivedReport>("1 ARRIVED goto=1 node=2 time=nan").find("'time'"), std::string::npos);
  EXPECT_NE(decodeError<FaultReport>("1 FAULT code=a/b").find("'code'"), std::string::npos);
  EXPECT_NE(decodeError<FaultReport>("1 FAULT code=" + std::string(65, 'a')).find("'code'"), std::string::npos);
  EXPECT_NE(decodeError<PoseReport>("1 POSE x=1 y=2 yaw=nan").find("'yaw'"), std::string::npos);
  EXPECT_NE(decodeError<HelloMessage>("0 HELLO version=1").find("'vehicle'"), std::string::npos);
  EXPECT_NE(decodeError<HelloMessage>("0 HELLO version=1 vehicle=a last_seq=x").find("'last_seq'"), std::string::npos);
  EXPECT_NE(decodeError<WelcomeMessage>("0 WELCOME version=1").find("'session'"), std::string::npos);
  EXPECT_NE(decodeError<AckMessage>("0 ACK").find("'ack'"), std::string::npos);
  EXPECT_NE(decodeError<PoseReport>("1 GOTO x=1").find("expected POSE"), std::string::npos);
  // Version 2's handshake: a nonce of 32 hex digits, a proof of 64.
  const std::string nonce(32, 'a');
  EXPECT_EQ(decodeError<ChallengeMessage>("0 CHALLENGE version=2 nonce=" + nonce), "");
  EXPECT_NE(decodeError<ChallengeMessage>("0 CHALLENGE version=2").find("'nonce'"), std::string::npos);
  EXPECT_NE(decodeError<ChallengeMessage>("0 CHALLENGE version=2 nonce=" + nonce + "0").find("'nonce'"),
            std::string::npos);
  EXPECT_NE(decodeError<ChallengeMessage>("0 CHALLENGE version=2 nonce=" + std::string(32, 'x')).find("'nonce'"),
            std::string::npos);
  EXPECT_NE(decodeError<ChallengeMessage>("5 CHALLENGE version=2 nonce=" + nonce).find("link message"),
            std::string::npos);
  EXPECT_EQ(decodeError<HelloMessage>("0 HELLO version=2 vehicle=a proof=" + std::string(64, 'F')), "");
  EXPECT_NE(decodeError<HelloMessage>("0 HELLO version=2 vehicle=a proof=" + std::string(63, 'f')).find("'proof'"),
            std::string::npos);
  HelloMessage hello;
  hello.vehicle = "agv_1";
  hello.proof = std::string(64, 'c');
  EXPECT_EQ(encode(toMessage(hello)), "0 HELLO version=2 vehicle=agv_1 proof=" + hello.proof + "\n");
  EXPECT_EQ(roundTrip(hello).proof, hello.proof);
  EXPECT_TRUE(isLinkType("CHALLENGE"));
}

TEST(GotoMessageTest, LinkMessagesCarrySeqZero)
{
  // Section 3: link messages carry seq 0; "5 HELLO" is not a HELLO, nor "2 ACK" an ACK.
  const std::string link = "is a link message: its seq must be 0, not 5";
  EXPECT_NE(decodeError<HelloMessage>("5 HELLO version=1 vehicle=agv_1").find("HELLO " + link), std::string::npos);
  EXPECT_NE(decodeError<WelcomeMessage>("5 WELCOME version=1 session=a").find(link), std::string::npos);
  EXPECT_NE(decodeError<RefusedMessage>("5 REFUSED reason=x").find(link), std::string::npos);
  EXPECT_NE(decodeError<AckMessage>("5 ACK ack=1").find(link), std::string::npos);
  EXPECT_EQ(decodeError<HelloMessage>("0 HELLO version=1 vehicle=agv_1"), "");
  // An ERROR is never faulted for its seq: it is never answered with an ERROR.
  EXPECT_EQ(decodeError<ErrorMessage>("5 ERROR ref=1 reason=x"), "");
  EXPECT_EQ(checkSeq(parseLine("5 ERROR ref=1 reason=x").message), "");
  EXPECT_NE(checkSeq(parseLine("5 HEARTBEAT").message).find(link), std::string::npos);
  EXPECT_EQ(checkSeq(parseLine("0 POSE x=1 y=2 yaw=0").message), "POSE needs a sequence number");
  EXPECT_EQ(checkSeq(parseLine("1 POSE x=1 y=2 yaw=0").message), "");
  EXPECT_TRUE(isLinkType("HEARTBEAT"));
  EXPECT_FALSE(isLinkType("GOTO"));
}

TEST(GotoMessageTest, ReportTimesAreOptionalAndKeepMicroseconds)
{
  EXPECT_EQ(roundTrip(ArrivedReport{1, 2}).time, kNoTime);
  EXPECT_EQ(encode(toMessage(ArrivedReport{1, 2})), "0 ARRIVED goto=1 node=2\n");
  ArrivedReport arrived{1, 2, 1234.56789};
  EXPECT_DOUBLE_EQ(roundTrip(arrived).time, 1234.56789);
  LiftedReport lifted{3, true, "", 0.05 * 7};
  EXPECT_NEAR(roundTrip(lifted).time, 0.35, 1e-9);
  EXPECT_EQ(roundTrip(LiftedReport{3, true, "", 0.0}).time, 0.0);
}

TEST(GotoMessageTest, DecodesByDirection)
{
  GotoPayload payload;
  EXPECT_EQ(decodeFromVehicle(parseLine("1 ARRIVED goto=3 node=4").message, payload), "");
  EXPECT_EQ(std::get<ArrivedReport>(payload).goto_seq, 3u);
  EXPECT_NE(decodeFromVehicle(parseLine("1 GOTO node=1 x=1 y=2 yaw=0 path=1,2").message, payload).find("unknown"),
            std::string::npos);
  EXPECT_EQ(decodeFromScheduler(parseLine("1 LIFT up=0").message, payload), "");
  EXPECT_FALSE(std::get<LiftCommand>(payload).up);
  EXPECT_NE(decodeFromScheduler(parseLine("1 POSE x=1 y=2 yaw=0").message, payload).find("unknown"), std::string::npos);
}

TEST(GotoMessageTest, PercentEncodingRoundTripsEveryByte)
{
  EXPECT_EQ(percentEncode("a b%c"), "a%20b%25c");
  EXPECT_EQ(percentEncode(""), "");
  std::string all;
  for (int c = 0; c < 256; ++c)
    all += static_cast<char>(c);
  const std::string encoded = percentEncode(all);
  for (char c : encoded)
    EXPECT_TRUE(c > 0x20 && c < 0x7F);
  std::string decoded;
  ASSERT_TRUE(percentDecode(encoded, decoded));
  EXPECT_EQ(decoded, all);
  ASSERT_TRUE(percentDecode("%7e%7E", decoded));
  EXPECT_EQ(decoded, "~~");
  for (const std::string bad : {"%", "%2", "a%", "%zz", "%2g"})
    EXPECT_FALSE(percentDecode(bad, decoded)) << bad;
}

TEST(GotoMessageTest, FormatsAndParsesNumbers)
{
  EXPECT_EQ(formatNumber(1.5, 3), "1.5");
  EXPECT_EQ(formatNumber(2.0, 3), "2");
  EXPECT_EQ(formatNumber(-0.0001, 3), "0");
  EXPECT_EQ(formatNumber(1.23456, 4), "1.2346");
  EXPECT_EQ(formatNumber(std::nan(""), 3), "nan");
  // Fixed notation up to the protocol's 64 characters, then the exponent form (fuzzer finding).
  EXPECT_EQ(formatNumber(1e59, 3).find('e'), std::string::npos);
  EXPECT_LE(formatNumber(-1e62, 3).size(), 64u);
  EXPECT_EQ(formatNumber(1e300, 3), "1e+300");
  EXPECT_EQ(formatNumber(-9.99e63, 3), "-9.99e+63");
  EXPECT_EQ(formatNumber(-1.7976931348623157e308, 3), "-1.7976931348623157e+308");
  double value = 0.0;
  EXPECT_TRUE(parseNumber("1e3", value));
  EXPECT_DOUBLE_EQ(value, 1000.0);
  EXPECT_TRUE(parseNumber("-.5", value));
  EXPECT_DOUBLE_EQ(value, -0.5);
  EXPECT_TRUE(parseNumber("nan", value));
  EXPECT_TRUE(std::isnan(value));
  for (const std::string bad : {"", "+1", " 1", "1 ", "0x10", "1e999", "inf", "-inf", "1,5", "1.2.3", "e5"})
    EXPECT_FALSE(parseNumber(bad, value)) << bad;
  std::uint64_t count = 0;
  EXPECT_TRUE(parseUnsigned("18446744073709551615", count));
  EXPECT_FALSE(parseUnsigned("18446744073709551616", count));
  EXPECT_FALSE(parseUnsigned("", count));
  EXPECT_FALSE(parseUnsigned("1a", count));
}

// Found by goto_codec_fuzzer: a number the codec reads (at most 64 characters, any exponent) must
// encode to one it reads again, else a decoded message cannot be sent on.
TEST(GotoMessageTest, HugeNumbersReadAreWrittenReadably)
{
  for (const std::string text : {"-9.99e63", "1e300", "-1.7976931348623157e308", "123456789e60"})
  {
    const ParseResult parsed = parseLine("1 POSE x=" + text + " y=0 yaw=" + text);
    ASSERT_TRUE(parsed.ok) << text;
    PoseReport pose;
    ASSERT_EQ(fromMessage(parsed.message, pose), "") << text;
    EXPECT_EQ(validateMessage(pose), "") << text;
    const ParseResult again = parseLine(encode(toMessage(pose)));
    ASSERT_TRUE(again.ok) << again.error;
    PoseReport decoded;
    ASSERT_EQ(fromMessage(again.message, decoded), "") << text;
    EXPECT_EQ(decoded.x, pose.x) << text;
  }
}

TEST(GotoMessageTest, ChecksMessagesBeforeSending)
{
  EXPECT_EQ(checkMessage(toMessage(PoseReport{})), "");
  EXPECT_NE(checkMessage(GotoMessage{1, "bad", {}}), "");
  EXPECT_NE(checkMessage(GotoMessage{1, "X", {{"k", "a b"}}}), "");
  EXPECT_NE(checkMessage(GotoMessage{1, "X", {{"k", ""}}}), "");
  EXPECT_NE(checkMessage(GotoMessage{1, "X", {{"K", "1"}}}), "");
  EXPECT_NE(checkMessage(GotoMessage{1, "X", {{"k", "1"}, {"k", "2"}}}), "");

  MoveCommand command;
  command.path = {{0, 0}};
  EXPECT_EQ(validateMessage(command), "");
  command.path.clear();
  EXPECT_NE(validateMessage(command), "");
  command.path = {{0, std::nan("")}};
  EXPECT_NE(validateMessage(command), "");
  command.path = {{0, 0}};
  command.x = INFINITY;
  EXPECT_NE(validateMessage(command), "");
  EXPECT_NE(validateMessage(FaultReport{"has space", ""}), "");
  EXPECT_NE(validateMessage(PoseReport{0, 0, std::nan("")}), "");
}

TEST(GotoMessageTest, RandomBytesNeverCrashAndWhatParsesReencodes)
{
  std::mt19937 random(20110601);
  const std::string alphabet = "0123456789 =%,;.-abcxyzGOTPSEHLAIFR\r\n\t";
  std::size_t accepted = 0;
  for (int i = 0; i < 20000; ++i)
  {
    std::string line(random() % 300, '\0');
    for (char& c : line)
      c = (i % 2 == 0) ? static_cast<char>(random() % 256) : alphabet[random() % alphabet.size()];
    if (i % 7 == 0)
      line = std::to_string(random()) + " " + line;
    ParseResult parsed;
    ASSERT_NO_THROW(parsed = parseLine(line, 256));
    if (!parsed.ok)
    {
      EXPECT_FALSE(parsed.error.empty());
      continue;
    }
    ++accepted;
    // What parses is canonical once re-encoded, and decoding it as anything never throws.
    const ParseResult again = parseLine(encode(parsed.message), 1 << 20);
    ASSERT_TRUE(again.ok) << again.error;
    EXPECT_EQ(encode(again.message), encode(parsed.message));
    GotoPayload payload;
    EXPECT_NO_THROW(decodeFromVehicle(parsed.message, payload));
    EXPECT_NO_THROW(decodeFromScheduler(parsed.message, payload));
  }
  EXPECT_GT(accepted, 0u);
}

TEST(GotoMessageTest, MutatedValidLinesNeverCrash)
{
  std::mt19937 random(7);
  MoveCommand command;
  command.path = {{1, 2}, {3, 4}, {5, 6}};
  const std::vector<std::string> valid = {encode(toMessage(command)), encode(toMessage(LiftedReport{2, false, "x y"})),
                                          encode(toMessage(HelloMessage{})), "12 ARRIVED goto=3 node=4\n"};
  for (int i = 0; i < 20000; ++i)
  {
    std::string line = valid[random() % valid.size()];
    for (int flips = 1 + random() % 4; flips > 0; --flips)
      line[random() % line.size()] = static_cast<char>(random() % 128);
    const ParseResult parsed = parseLine(line);
    if (!parsed.ok)
      continue;
    GotoPayload payload;
    HelloMessage hello;
    EXPECT_NO_THROW(decodeFromVehicle(parsed.message, payload));
    EXPECT_NO_THROW(decodeFromScheduler(parsed.message, payload));
    EXPECT_NO_THROW(fromMessage(parsed.message, hello));
  }
}

}  // namespace
}  // namespace goto_protocol
