#include <gtest/gtest.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "goto_protocol/client.h"
#include "goto_protocol/server.h"

namespace goto_protocol
{
namespace
{
namespace asio = boost::asio;
using boost::asio::ip::tcp;
using boost::system::error_code;

/// The fleet key of these tests.
const GotoKey kFleetKey = {0x5a, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0a,
                           0x0b, 0x0c, 0x0d, 0x0e, 0x0f, 0x10, 0x11, 0x12, 0x13, 0x14, 0x15,
                           0x16, 0x17, 0x18, 0x19, 0x1a, 0x1b, 0x1c, 0x1d, 0x1e, 0xa5};

double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A hand-written vehicle on a non-blocking socket, so the test thread can also poll the server.
class RawClient
{
public:
  /// @param receive_buffer  SO_RCVBUF before connecting (0: the default), to make a slow reader
  RawClient(asio::io_context& io, unsigned short port, int receive_buffer = 0) : socket_(io)
  {
    socket_.open(tcp::v4());
    if (receive_buffer > 0)
      socket_.set_option(asio::socket_base::receive_buffer_size(receive_buffer));
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    socket_.non_blocking(true);
  }

  void write(const std::string& bytes)
  {
    out_ += bytes;
    flush();
  }
  /// Writes what the socket takes now.
  void flush()
  {
    while (!out_.empty() && !closed_)
    {
      error_code ec;
      const std::size_t n = socket_.write_some(asio::buffer(out_), ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again)
        return;
      if (ec)
      {
        closed_ = true;
        return;
      }
      out_.erase(0, n);
    }
  }
  /// Reads what has arrived; notes the peer's close.
  void read()
  {
    char buffer[65536];
    while (!closed_)
    {
      error_code ec;
      const std::size_t n = socket_.read_some(asio::buffer(buffer), ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again)
        return;
      if (ec)
      {
        closed_ = true;
        return;
      }
      in_.append(buffer, n);
    }
  }
  /// The oldest complete line received and not yet taken, without '\n'; false if none.
  bool nextLine(std::string& line)
  {
    const std::size_t end = in_.find('\n', taken_);
    if (end == std::string::npos)
      return false;
    line = in_.substr(taken_, end - taken_);
    taken_ = end + 1;
    if (taken_ > 65536)
    {
      in_.erase(0, taken_);
      taken_ = 0;
    }
    return true;
  }
  /// Every complete line not yet taken.
  std::vector<std::string> takeLines()
  {
    std::vector<std::string> lines;
    std::string line;
    while (nextLine(line))
      lines.push_back(line);
    return lines;
  }
  bool closed() const { return closed_; }
  bool flushed() const { return out_.empty(); }
  void close()
  {
    error_code ec;
    socket_.close(ec);
    closed_ = true;
  }

private:
  tcp::socket socket_;
  std::string out_;
  std::string in_;
  std::size_t taken_ = 0;  ///< in_ before this was returned by nextLine
  bool closed_ = false;
};

/// Records every callback as a line of text, and the typed reports.
class Recorder : public GotoServerHandler
{
public:
  std::set<std::string> known = {"agv_1", "agv_2", "agv_3"};
  std::vector<std::string> log;
  std::vector<std::string> notices;
  std::vector<PoseReport> poses;
  std::vector<ArrivedReport> arrived;
  std::vector<LiftedReport> lifted;
  std::vector<FaultReport> faults;
  std::map<std::string, std::string> disconnect_reason;
  std::uint64_t refused_goto = 0;  ///< ARRIVED for this goto is answered with a refusal

  bool knownVehicle(const std::string& vehicle) override { return known.count(vehicle) > 0; }
  void onConnected(const std::string& vehicle, bool resumed) override
  {
    log.push_back("connected " + vehicle + (resumed ? " resumed" : " fresh"));
  }
  void onDisconnected(const std::string& vehicle, const std::string& reason) override
  {
    log.push_back("disconnected " + vehicle);
    disconnect_reason[vehicle] = reason;
  }
  std::string onArrived(const std::string& /*vehicle*/, const ArrivedReport& report) override
  {
    arrived.push_back(report);
    return report.goto_seq == refused_goto ? "no such GOTO" : "";
  }
  std::string onLifted(const std::string& /*vehicle*/, const LiftedReport& report) override
  {
    lifted.push_back(report);
    return "";
  }
  void onPose(const std::string& /*vehicle*/, const PoseReport& report) override { poses.push_back(report); }
  void onFault(const std::string& /*vehicle*/, const FaultReport& report) override { faults.push_back(report); }
  void onNotice(const std::string& peer, const std::string& text) override { notices.push_back(peer + ": " + text); }

  std::size_t count(const std::string& entry) const { return std::count(log.begin(), log.end(), entry); }
};

class GotoServerTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    options_.port = 0;
    options_.session_epoch = "test";
  }

  void start()
  {
    server_ = std::make_unique<GotoServer>(kFleetKey, handler_, options_);
    ASSERT_NE(server_->port(), 0);
  }

  std::unique_ptr<RawClient> connect(int receive_buffer = 0)
  {
    return std::make_unique<RawClient>(io_, server_->port(), receive_buffer);
  }

  /// Polls the server and services the clients until done() or the deadline; whether done.
  bool pumpUntil(const std::function<bool()>& done, std::vector<RawClient*> clients = {}, double timeout_s = 3.0)
  {
    const double deadline = steadyNow() + timeout_s;
    while (true)
    {
      server_->poll(steadyNow());
      for (RawClient* client : clients)
      {
        client->flush();
        client->read();
      }
      if (done())
        return true;
      if (steadyNow() > deadline)
        return false;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  /// Takes lines from client up to the first that satisfies match (all taken kept in *all if given);
  /// that line, or "" at the deadline. Lines after it stay for the next call.
  std::string waitForLine(RawClient& client, const std::function<bool(const std::string&)>& match,
                          std::vector<std::string>* all = nullptr, double timeout_s = 3.0)
  {
    std::string found;
    pumpUntil(
      [&]
      {
        std::string line;
        while (found.empty() && client.nextLine(line))
        {
          if (all != nullptr)
            all->push_back(line);
          if (match(line))
            found = line;
        }
        return !found.empty();
      },
      {&client}, timeout_s);
    return found;
  }

  std::string waitForPrefix(RawClient& client, const std::string& prefix, std::vector<std::string>* all = nullptr)
  {
    return waitForLine(
      client, [&](const std::string& line) { return line.rfind(prefix, 0) == 0; }, all);
  }

  /// The reason of the REFUSED client receives (decoded), "" if none comes.
  std::string refusal(RawClient& client)
  {
    RefusedMessage refused;
    const std::string line = waitForPrefix(client, "0 REFUSED ");
    return line.empty() || !fromMessage(parseLine(line).message, refused).empty() ? "" : refused.reason;
  }

  bool waitClosed(RawClient& client)
  {
    return pumpUntil([&] { return client.closed(); }, {&client});
  }

  /// The nonce of the CHALLENGE client received (taken from its lines), "" if none came.
  std::string challengeNonce(RawClient& client)
  {
    const std::string challenge = waitForPrefix(client, "0 CHALLENGE ");
    const std::size_t at = challenge.find(" nonce=");
    EXPECT_NE(at, std::string::npos) << "no CHALLENGE";
    return at == std::string::npos ? "" : challenge.substr(at + 7, 2 * kGotoNonceBytes);
  }

  /// The HELLO line a vehicle with fleet_key's key for vehicle answers client's CHALLENGE with.
  std::string provenHello(RawClient& client, const std::string& vehicle, const std::string& session = "",
                          const std::string& last_seq = "", const GotoKey& fleet_key = kFleetKey)
  {
    const std::string nonce = challengeNonce(client);
    std::string line = "0 HELLO version=2 vehicle=" + vehicle;
    if (!session.empty())
      line += " session=" + session;
    if (!last_seq.empty())
      line += " last_seq=" + last_seq;
    return line + " proof=" + helloProof(deriveVehicleKey(fleet_key, vehicle), nonce, vehicle, session, last_seq) +
           "\n";
  }

  /// A raw client with a session for vehicle (fresh HELLO); the WELCOME line in *welcome.
  std::unique_ptr<RawClient> handshake(const std::string& vehicle, std::string* welcome = nullptr)
  {
    auto client = connect();
    client->write(provenHello(*client, vehicle));
    const std::string line = waitForPrefix(*client, "0 WELCOME ");
    EXPECT_FALSE(line.empty()) << "no WELCOME for " << vehicle;
    if (welcome != nullptr)
      *welcome = line;
    return client;
  }

  MoveCommand command(GotoNodeId node, std::size_t path_points = 2) const
  {
    MoveCommand goto_command;
    goto_command.node = node;
    goto_command.x = 1.0 * node;
    for (std::size_t i = 0; i < path_points; ++i)
      goto_command.path.push_back({100.125 + i, 200.375});
    return goto_command;
  }

  GotoServerOptions options_;
  Recorder handler_;
  asio::io_context io_;
  std::unique_ptr<GotoServer> server_;
};

TEST_F(GotoServerTest, HandshakeWelcomesAKnownVehicle)
{
  start();
  std::string welcome;
  auto client = handshake("agv_1", &welcome);
  EXPECT_EQ(welcome, "0 WELCOME version=2 session=test-1");
  EXPECT_TRUE(pumpUntil([&] { return handler_.count("connected agv_1 fresh") == 1; }));
  EXPECT_TRUE(server_->connected("agv_1"));
  EXPECT_EQ(server_->connectionCount(), 1u);
}

TEST_F(GotoServerTest, RefusesAnUnknownVehicleAndCloses)
{
  start();
  auto client = connect();
  client->write(provenHello(*client, "ghost"));
  EXPECT_EQ(waitForPrefix(*client, "0 REFUSED"), "0 REFUSED reason=unknown%20vehicle%20ghost");
  EXPECT_TRUE(waitClosed(*client));
  EXPECT_FALSE(server_->connected("ghost"));
  client->close();  // the server lingers for our EOF before closing its end
  EXPECT_TRUE(pumpUntil([&] { return server_->connectionCount() == 0; }));
  EXPECT_FALSE(handler_.notices.empty());
}

TEST_F(GotoServerTest, RefusesASecondSessionAndKeepsTheFirst)
{
  start();
  auto first = handshake("agv_1");
  auto second = connect();
  second->write(provenHello(*second, "agv_1"));
  EXPECT_EQ(waitForPrefix(*second, "0 REFUSED"), "0 REFUSED reason=vehicle%20agv_1%20already%20has%20a%20session");
  EXPECT_TRUE(waitClosed(*second));
  first->write("1 POSE x=1 y=2 yaw=3\n");
  EXPECT_EQ(waitForPrefix(*first, "0 ACK"), "0 ACK ack=1");
  EXPECT_TRUE(server_->connected("agv_1"));
  EXPECT_EQ(handler_.poses.size(), 1u);
}

TEST_F(GotoServerTest, RefusesGarbageBeforeHello)
{
  start();
  auto client = connect();
  client->write(std::string("\x00\xff\x13garbage\nmore\n", 16));
  EXPECT_EQ(waitForPrefix(*client, "0 REFUSED").rfind("0 REFUSED reason=malformed%20first%20message", 0), 0u);
  EXPECT_TRUE(waitClosed(*client));
}

TEST_F(GotoServerTest, GarbageAfterHandshakeGetsErrorsAndTheSessionGoesOn)
{
  start();
  auto client = handshake("agv_1");
  std::mt19937 random(1234);
  std::string garbage(64 * 1024, '\0');
  for (char& c : garbage)
    c = static_cast<char>(random() % 256);
  client->write(garbage + "\n");
  client->write("1 POSE x=7 y=8 yaw=0\n");
  std::vector<std::string> lines;
  EXPECT_EQ(waitForPrefix(*client, "0 ACK ack=1", &lines), "0 ACK ack=1");
  std::size_t errors = 0;
  for (const std::string& line : lines)
  {
    const ParseResult parsed = parseLine(line);
    EXPECT_TRUE(parsed.ok) << "the server only sends well-formed lines: " << line;
    errors += parsed.message.type == "ERROR" ? 1 : 0;
  }
  EXPECT_GT(errors, 10u);
  ASSERT_EQ(handler_.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(handler_.poses[0].x, 7.0);
  EXPECT_TRUE(server_->connected("agv_1"));
}

TEST_F(GotoServerTest, AReportTheHandlerRefusesIsAnsweredWithError)
{
  handler_.refused_goto = 999;
  start();
  auto client = handshake("agv_1");
  client->write("1 ARRIVED goto=999 node=0\n");
  std::vector<std::string> lines;
  EXPECT_EQ(waitForPrefix(*client, "0 ERROR", &lines), "0 ERROR ref=1 reason=no%20such%20GOTO");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "0 ACK ack=1"), lines.end()) << "processed all the same";
  client->write("2 ARRIVED goto=1 node=0\n");
  lines.clear();
  EXPECT_EQ(waitForPrefix(*client, "0 ACK ack=2", &lines), "0 ACK ack=2");
  EXPECT_EQ(std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("0 ERROR", 0) == 0; }),
            0);
  EXPECT_TRUE(server_->connected("agv_1"));
  EXPECT_EQ(handler_.arrived.size(), 2u);
}

TEST_F(GotoServerTest, PartialLinesAcrossWrites)
{
  start();
  auto client = connect();
  const std::string hello = provenHello(*client, "agv_2");
  for (char c : hello)
  {
    client->write(std::string(1, c));
    pumpUntil([] { return true; }, {client.get()});
  }
  EXPECT_FALSE(waitForPrefix(*client, "0 WELCOME").empty());
  for (const std::string part : {"1 LIFTED li", "ft=3 ok=0 reas", "on=no%20pallet"})
  {
    client->write(part);
    pumpUntil([] { return false; }, {client.get()}, 0.02);
    EXPECT_TRUE(handler_.lifted.empty()) << "reported before the line was complete";
  }
  client->write("\n");
  EXPECT_TRUE(pumpUntil([&] { return handler_.lifted.size() == 1; }));
  EXPECT_EQ(handler_.lifted[0].reason, "no pallet");
  EXPECT_FALSE(handler_.lifted[0].ok);
}

TEST_F(GotoServerTest, OversizedLinesAreAnsweredAndSkipped)
{
  start();
  auto client = handshake("agv_1");
  client->write("1 POSE x=1 y=2 yaw=0 pad=" + std::string(100000, 'p') + "\n2 POSE x=3 y=4 yaw=0\n");
  std::vector<std::string> lines;
  EXPECT_EQ(waitForPrefix(*client, "0 ACK ack=2", &lines), "0 ACK ack=2");
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "0 ERROR ref=1 reason=line%20longer%20than%204096%20bytes");
  EXPECT_EQ(lines[1], "0 ACK ack=1");
  ASSERT_EQ(handler_.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(handler_.poses[0].x, 3.0);
}

TEST_F(GotoServerTest, AFloodOfTenThousandMessages)
{
  start();
  auto client = handshake("agv_1");
  std::string flood;
  for (int seq = 1; seq <= 10000; ++seq)
    flood += std::to_string(seq) + " POSE x=" + std::to_string(seq) + " y=0 yaw=0\n";
  client->write(flood);
  EXPECT_FALSE(waitForPrefix(*client, "0 ACK ack=10000").empty());
  ASSERT_EQ(handler_.poses.size(), 10000u);
  for (int i = 0; i < 10000; ++i)
    ASSERT_DOUBLE_EQ(handler_.poses[i].x, i + 1.0);
}

TEST_F(GotoServerTest, AbruptDisconnectMidLineThenResume)
{
  start();
  std::string welcome;
  auto client = handshake("agv_1", &welcome);
  client->write("1 ARRIVED goto=1 no");
  pumpUntil([] { return true; }, {client.get()});
  client->close();
  EXPECT_TRUE(pumpUntil([&] { return handler_.count("disconnected agv_1") == 1; }));
  EXPECT_FALSE(server_->connected("agv_1"));
  EXPECT_TRUE(handler_.arrived.empty());

  auto again = connect();
  again->write(provenHello(*again, "agv_1", "test-1", "0") + "1 ARRIVED goto=1 node=7\n");
  EXPECT_EQ(waitForPrefix(*again, "0 WELCOME"), "0 WELCOME version=2 session=test-1 resume=0");
  EXPECT_FALSE(waitForPrefix(*again, "0 ACK ack=1").empty());
  ASSERT_EQ(handler_.arrived.size(), 1u);
  EXPECT_EQ(handler_.arrived[0].node, 7u);
  EXPECT_EQ(handler_.count("connected agv_1 resumed"), 1u);
}

TEST_F(GotoServerTest, ReconnectResendsUnackedGotosAndDuplicatesNothing)
{
  start();
  auto client = handshake("agv_1");
  const std::uint64_t first = server_->send("agv_1", command(21));
  EXPECT_EQ(first, 1u);
  EXPECT_EQ(waitForPrefix(*client, "1 GOTO").rfind("1 GOTO node=21 ", 0), 0u);
  client->write("1 ARRIVED goto=1 node=21\n");
  EXPECT_FALSE(waitForPrefix(*client, "0 ACK ack=1").empty());
  client->close();  // GOTO 1 never acknowledged
  EXPECT_TRUE(pumpUntil([&] { return handler_.count("disconnected agv_1") == 1; }));
  EXPECT_EQ(server_->send("agv_1", command(22)), 2u) << "queued while disconnected";
  EXPECT_EQ(server_->unacknowledged("agv_1"), 2u);

  // The vehicle had not processed GOTO 1: both are resent, in order.
  auto second = connect();
  second->write(provenHello(*second, "agv_1", "test-1", "0"));
  std::vector<std::string> lines;
  EXPECT_FALSE(waitForPrefix(*second, "2 GOTO", &lines).empty());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "0 WELCOME version=2 session=test-1 resume=1");
  EXPECT_EQ(lines[1].rfind("1 GOTO node=21 ", 0), 0u);
  EXPECT_EQ(lines[2].rfind("2 GOTO node=22 ", 0), 0u);
  // The vehicle resends its ARRIVED too (it missed the ACK): acknowledged, not reported again.
  second->write("1 ARRIVED goto=1 node=21\n0 ACK ack=1\n");
  EXPECT_FALSE(waitForPrefix(*second, "0 ACK ack=1").empty());
  EXPECT_TRUE(pumpUntil([&] { return server_->unacknowledged("agv_1") == 1; }));
  EXPECT_EQ(handler_.arrived.size(), 1u);
  second->close();
  EXPECT_TRUE(pumpUntil([&] { return handler_.count("disconnected agv_1") == 2; }));

  // It processed GOTO 2 but the ACK was lost: nothing is resent.
  auto third = connect();
  third->write(provenHello(*third, "agv_1", "test-1", "2"));
  EXPECT_EQ(waitForPrefix(*third, "0 WELCOME"), "0 WELCOME version=2 session=test-1 resume=1");
  EXPECT_EQ(server_->unacknowledged("agv_1"), 0u);
  third->write("2 POSE x=0 y=0 yaw=0\n");
  lines.clear();
  EXPECT_FALSE(waitForPrefix(*third, "0 ACK ack=2", &lines).empty());
  for (const std::string& line : lines)
    EXPECT_EQ(line.find("GOTO"), std::string::npos) << line;
  EXPECT_EQ(handler_.count("connected agv_1 resumed"), 2u);
}

TEST_F(GotoServerTest, OutputIsPendingUntilHandedToTheSocket)
{
  start();
  auto client = handshake("agv_1");
  EXPECT_TRUE(pumpUntil([&] { return !server_->outputPending(); }));
  EXPECT_EQ(server_->send("agv_1", command(21)), 1u);
  EXPECT_TRUE(server_->outputPending()) << "queued, not yet written";
  EXPECT_TRUE(pumpUntil([&] { return !server_->outputPending(); }));
  EXPECT_EQ(waitForPrefix(*client, "1 GOTO").rfind("1 GOTO node=21 ", 0), 0u);
}

TEST_F(GotoServerTest, AClientThatNeverReadsIsDroppedAndOthersAreServed)
{
  options_.max_output_bytes = 64 * 1024;
  options_.max_unacked = 1000000;
  options_.heartbeat_timeout_s = 30.0;
  start();
  auto stuck = connect(4096);
  stuck->write(provenHello(*stuck, "agv_1"));
  ASSERT_TRUE(pumpUntil([&] { return server_->connected("agv_1"); }, {stuck.get()}));
  auto other = handshake("agv_2");

  // About 3.7 kB per GOTO; the stuck client reads nothing from here on.
  const MoveCommand big = command(5, 200);
  std::uint64_t other_seq = 0;
  std::size_t other_acks = 0;
  std::size_t sent = 0;
  const double deadline = steadyNow() + 10.0;
  while (server_->connected("agv_1") && steadyNow() < deadline && sent < 20000)
  {
    for (int i = 0; i < 20; ++i, ++sent)
      server_->send("agv_1", big);
    other->write(std::to_string(++other_seq) + " POSE x=1 y=1 yaw=0\n");
    const double now = steadyNow();
    server_->poll(now);
    other->flush();
    other->read();
    for (const std::string& line : other->takeLines())
      other_acks += line.rfind("0 ACK", 0) == 0 ? 1 : 0;
  }
  EXPECT_FALSE(server_->connected("agv_1")) << "after " << sent << " GOTOs";
  EXPECT_NE(handler_.disconnect_reason["agv_1"].find("not reading"), std::string::npos);
  // The other vehicle was served all along, and still is.
  other->write(std::to_string(++other_seq) + " POSE x=2 y=2 yaw=0\n");
  EXPECT_FALSE(waitForPrefix(*other, "0 ACK ack=" + std::to_string(other_seq)).empty());
  EXPECT_GE(other_acks + 1, other_seq / 2);
  EXPECT_TRUE(server_->connected("agv_2"));
  EXPECT_EQ(handler_.poses.size(), other_seq);
}

TEST_F(GotoServerTest, ASilentClientTimesOut)
{
  options_.heartbeat_timeout_s = 0.3;
  options_.heartbeat_period_s = 0.1;
  start();
  auto silent = handshake("agv_1");
  const double start_time = steadyNow();
  std::vector<std::string> lines;
  EXPECT_TRUE(pumpUntil(
    [&]
    {
      for (const std::string& line : silent->takeLines())
        lines.push_back(line);
      return handler_.count("disconnected agv_1") == 1;
    },
    {silent.get()}, 3.0));
  const double elapsed = steadyNow() - start_time;
  EXPECT_GE(elapsed, 0.25);
  EXPECT_LT(elapsed, 1.5);
  EXPECT_NE(handler_.disconnect_reason["agv_1"].find("heartbeat timeout"), std::string::npos);
  EXPECT_GE(std::count(lines.begin(), lines.end(), "0 HEARTBEAT"), 1);
  EXPECT_TRUE(waitClosed(*silent));
}

TEST_F(GotoServerTest, AClientSendingHeartbeatsStaysConnected)
{
  options_.heartbeat_timeout_s = 0.3;
  options_.heartbeat_period_s = 0.1;
  start();
  auto client = handshake("agv_1");
  const double until = steadyNow() + 1.0;
  double next_beat = 0.0;
  pumpUntil(
    [&]
    {
      if (steadyNow() >= next_beat)
      {
        client->write("0 HEARTBEAT\n");
        next_beat = steadyNow() + 0.1;
      }
      return steadyNow() >= until;
    },
    {client.get()}, 2.0);
  EXPECT_TRUE(server_->connected("agv_1"));
  EXPECT_EQ(handler_.count("disconnected agv_1"), 0u);
}

TEST_F(GotoServerTest, BlankLinesBeforeHelloDoNotHoldTheConnectionSlots)
{
  // Section 6: a connection that never says HELLO is closed after the timeout, even if it sends
  // blank lines (which count as received): otherwise max_connections of them lock every vehicle out.
  options_.heartbeat_timeout_s = 0.3;
  options_.heartbeat_period_s = 0.1;
  options_.max_connections = 64;
  start();
  std::vector<std::unique_ptr<RawClient>> idlers;
  std::vector<RawClient*> all;
  for (std::size_t i = 0; i < options_.max_connections; ++i)
  {
    idlers.push_back(connect());
    all.push_back(idlers.back().get());
  }
  ASSERT_TRUE(pumpUntil([&] { return server_->connectionCount() == options_.max_connections; }, all));
  double next_blank = 0.0;
  const auto keepSendingBlankLines = [&]
  {
    if (steadyNow() < next_blank)
      return;
    for (RawClient* idler : all)
      if (!idler->closed())
        idler->write("\n");
    next_blank = steadyNow() + 0.05;
  };
  auto locked_out = connect();
  all.push_back(locked_out.get());
  EXPECT_EQ(waitForPrefix(*locked_out, "0 REFUSED"), "0 REFUSED reason=too%20many%20connections%20(64)");

  const double start_time = steadyNow();
  EXPECT_TRUE(pumpUntil(
    [&]
    {
      keepSendingBlankLines();
      return std::all_of(idlers.begin(), idlers.end(), [](const auto& idler) { return idler->closed(); });
    },
    all, 5.0))
    << "connections sending blank lines before HELLO were never closed";
  EXPECT_LT(steadyNow() - start_time, 2.0);
  std::string first;
  ASSERT_TRUE(idlers.front()->nextLine(first));
  EXPECT_EQ(first.rfind("0 CHALLENGE version=2 nonce=", 0), 0u) << first;
  ASSERT_TRUE(idlers.front()->nextLine(first));
  EXPECT_EQ(first, "0 REFUSED reason=no%20HELLO%20within%200.3%20s%20of%20connecting");
  for (auto& idler : idlers)
    idler->close();
  locked_out->close();
  EXPECT_TRUE(pumpUntil([&] { return server_->connectionCount() == 0; }));
  auto vehicle = handshake("agv_1");
  EXPECT_TRUE(server_->connected("agv_1"));
}

TEST_F(GotoServerTest, RefusesConnectionsBeyondTheLimit)
{
  options_.max_connections = 2;
  start();
  auto a = handshake("agv_1");
  auto b = handshake("agv_2");
  auto c = connect();
  EXPECT_EQ(waitForPrefix(*c, "0 REFUSED"), "0 REFUSED reason=too%20many%20connections%20(2)");
  EXPECT_TRUE(waitClosed(*c));
  EXPECT_TRUE(server_->connected("agv_1"));
}

TEST_F(GotoServerTest, SendRejectsInvalidCommands)
{
  start();
  std::string error;
  EXPECT_EQ(server_->send("agv_1", MoveCommand(), &error), 0u);
  EXPECT_NE(error.find("path"), std::string::npos);
  EXPECT_EQ(server_->send("bad id", LiftCommand(), &error), 0u);
  EXPECT_EQ(server_->send("agv_1", command(1, 1000), &error), 0u);
  EXPECT_NE(error.find("longer than"), std::string::npos);
  EXPECT_EQ(server_->send("agv_1", LiftCommand()), 1u);
}

TEST_F(GotoServerTest, AWrongKeyIsRefusedAndLoggedWithTheVehicleAndAddress)
{
  start();
  GotoKey other_fleet = kFleetKey;
  other_fleet[5] ^= 0x40;
  auto client = connect();
  client->write(provenHello(*client, "agv_1", "", "", other_fleet));
  EXPECT_EQ(refusal(*client),
            "authentication failed for vehicle agv_1: wrong proof (another key, or not for this "
            "connection's nonce)");
  EXPECT_TRUE(waitClosed(*client));
  EXPECT_FALSE(server_->connected("agv_1"));
  EXPECT_EQ(handler_.count("connected agv_1 fresh"), 0u);
  // The log line names the vehicle claimed and the address the claim came from.
  EXPECT_TRUE(pumpUntil(
    [&]
    {
      for (const std::string& notice : handler_.notices)
        if (notice.rfind("127.0.0.1:", 0) == 0 &&
            notice.find("authentication failed for vehicle agv_1") != std::string::npos)
          return true;
      return false;
    }))
    << "no notice naming the peer and the vehicle";
  // Another vehicle's own key does not open agv_1's session either.
  auto lender = connect();
  const std::string nonce = challengeNonce(*lender);
  lender->write("0 HELLO version=2 vehicle=agv_1 proof=" +
                helloProof(deriveVehicleKey(kFleetKey, "agv_2"), nonce, "agv_1", "", "") + "\n");
  EXPECT_NE(refusal(*lender).find("wrong proof"), std::string::npos);
  EXPECT_FALSE(server_->connected("agv_1"));
}

TEST_F(GotoServerTest, AHelloWithoutProofIsRefused)
{
  start();
  auto client = connect();
  challengeNonce(*client);
  client->write("0 HELLO version=2 vehicle=agv_1\n");
  EXPECT_EQ(refusal(*client).rfind("authentication failed for vehicle agv_1: no proof", 0), 0u);
  EXPECT_TRUE(waitClosed(*client));
  // A version-1 vehicle (which never proves anything) is told why.
  auto old = connect();
  old->write("0 HELLO version=1 vehicle=agv_1\n");
  EXPECT_EQ(refusal(*old).rfind("unsupported version 1", 0), 0u);
  EXPECT_FALSE(server_->connected("agv_1"));
}

TEST_F(GotoServerTest, AHelloReplayedOnAnotherConnectionIsRefused)
{
  start();
  auto first = connect();
  const std::string recorded = provenHello(*first, "agv_1");
  first->write(recorded);
  ASSERT_FALSE(waitForPrefix(*first, "0 WELCOME ").empty());
  first->close();
  ASSERT_TRUE(pumpUntil([&] { return handler_.count("disconnected agv_1") == 1; }));
  // An eavesdropper replays the vehicle's HELLO: the new connection's nonce makes it worthless.
  auto replay = connect();
  EXPECT_FALSE(challengeNonce(*replay).empty());
  replay->write(recorded);
  EXPECT_NE(refusal(*replay).find("wrong proof"), std::string::npos);
  EXPECT_TRUE(waitClosed(*replay));
  EXPECT_FALSE(server_->connected("agv_1"));
  EXPECT_EQ(handler_.count("connected agv_1 fresh"), 1u);
}

TEST_F(GotoServerTest, EveryConnectionGetsAFreshNonce)
{
  start();
  std::set<std::string> nonces;
  for (int i = 0; i < 20; ++i)
  {
    auto client = connect();
    const std::string nonce = challengeNonce(*client);
    EXPECT_TRUE(isHexDigits(nonce, 2 * kGotoNonceBytes)) << nonce;
    nonces.insert(nonce);
  }
  EXPECT_EQ(nonces.size(), 20u);
}

/// A vehicle built on GotoClient, recording what it hears.
class Vehicle : public GotoClientHandler
{
public:
  std::vector<std::string> log;
  std::vector<std::pair<std::uint64_t, MoveCommand>> gotos;
  std::vector<std::pair<std::uint64_t, LiftCommand>> lifts;
  std::size_t refusals = 0;

  void onConnected(bool resumed) override { log.push_back(resumed ? "connected resumed" : "connected fresh"); }
  void onDisconnected(const std::string& /*reason*/) override { log.push_back("disconnected"); }
  std::string refusal;  ///< the last refusal's reason
  void onRefused(const std::string& reason) override
  {
    ++refusals;
    refusal = reason;
  }
  void onGoto(std::uint64_t seq, const MoveCommand& command) override { gotos.emplace_back(seq, command); }
  void onLift(std::uint64_t seq, const LiftCommand& command) override { lifts.emplace_back(seq, command); }
};

class GotoClientServerTest : public GotoServerTest
{
protected:
  GotoClientOptions clientOptions(const std::string& vehicle) const
  {
    GotoClientOptions options;
    options.vehicle_id = vehicle;
    options.key = deriveVehicleKey(kFleetKey, vehicle);
    options.port = server_->port();
    options.reconnect_min_s = 0.02;
    options.reconnect_max_s = 0.1;
    return options;
  }

  bool pumpBoth(GotoClient& client, const std::function<bool()>& done, double timeout_s = 3.0)
  {
    return pumpUntil(
      [&]
      {
        client.poll(steadyNow());
        return done();
      },
      {}, timeout_s);
  }
};

TEST_F(GotoClientServerTest, EndToEnd)
{
  start();
  Vehicle vehicle;
  GotoClient client(clientOptions("agv_3"), vehicle);
  ASSERT_TRUE(pumpBoth(client, [&] { return client.connected() && server_->connected("agv_3"); }));
  EXPECT_EQ(vehicle.log, std::vector<std::string>{"connected fresh"});

  MoveCommand target = command(42, 3);
  target.yaw = 1.5;
  target.stop = true;
  const std::uint64_t goto_seq = server_->send("agv_3", target);
  ASSERT_TRUE(pumpBoth(client, [&] { return vehicle.gotos.size() == 1; }));
  EXPECT_EQ(vehicle.gotos[0].first, goto_seq);
  EXPECT_EQ(vehicle.gotos[0].second.node, 42u);
  EXPECT_DOUBLE_EQ(vehicle.gotos[0].second.yaw, 1.5);
  EXPECT_TRUE(vehicle.gotos[0].second.stop);
  ASSERT_EQ(vehicle.gotos[0].second.path.size(), 3u);

  EXPECT_NE(client.sendPose(PoseReport{1.5, 2.5, 0.25}), 0u);
  EXPECT_NE(client.sendArrived(ArrivedReport{goto_seq, 42}), 0u);
  const std::uint64_t lift_seq = server_->send("agv_3", LiftCommand{true});
  ASSERT_TRUE(pumpBoth(client, [&] { return vehicle.lifts.size() == 1; }));
  EXPECT_EQ(vehicle.lifts[0].first, lift_seq);
  client.sendLifted(LiftedReport{lift_seq, true, ""});
  client.sendFault(FaultReport{"obstacle", "box in the aisle"});
  ASSERT_TRUE(pumpBoth(client, [&] { return handler_.faults.size() == 1 && client.unacknowledged() == 0; }));
  ASSERT_EQ(handler_.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(handler_.poses[0].y, 2.5);
  ASSERT_EQ(handler_.arrived.size(), 1u);
  EXPECT_EQ(handler_.arrived[0].goto_seq, goto_seq);
  ASSERT_EQ(handler_.lifted.size(), 1u);
  EXPECT_EQ(handler_.lifted[0].lift_seq, lift_seq);
  EXPECT_EQ(handler_.faults[0].text, "box in the aisle");
  EXPECT_TRUE(pumpBoth(client, [&] { return server_->unacknowledged("agv_3") == 0; }));
  // Both ends count the commands of the session alike (the lock-step compares them).
  EXPECT_EQ(server_->commandsSent("agv_3"), 2u);
  EXPECT_EQ(client.commandsReceived(), 2u);
  EXPECT_EQ(server_->commandsSent("agv_1"), 0u);
}

TEST_F(GotoClientServerTest, ResumesAfterADroppedConnection)
{
  start();
  Vehicle vehicle;
  GotoClient client(clientOptions("agv_1"), vehicle);
  ASSERT_TRUE(pumpBoth(client, [&] { return client.connected(); }));
  client.disconnect("cable pulled");
  EXPECT_EQ(client.sendPose(PoseReport{}), 0u) << "no pose while disconnected";
  const std::uint64_t arrived = client.sendArrived(ArrivedReport{9, 9});
  EXPECT_EQ(arrived, 1u);
  ASSERT_TRUE(pumpUntil([&] { return !server_->connected("agv_1"); }));
  server_->send("agv_1", command(7));

  ASSERT_TRUE(pumpBoth(client, [&] { return vehicle.gotos.size() == 1 && handler_.arrived.size() == 1; }));
  EXPECT_EQ(vehicle.log, (std::vector<std::string>{"connected fresh", "disconnected", "connected resumed"}));
  EXPECT_EQ(vehicle.gotos[0].second.node, 7u);
  // Quiet for a while: nothing comes twice.
  pumpBoth(
    client, [] { return false; }, 0.2);
  EXPECT_EQ(vehicle.gotos.size(), 1u);
  EXPECT_EQ(handler_.arrived.size(), 1u);
  EXPECT_EQ(handler_.count("connected agv_1 resumed"), 1u);
}

TEST_F(GotoClientServerTest, StartsAfreshWhenTheSchedulerRestarts)
{
  start();
  const unsigned short port = server_->port();
  Vehicle vehicle;
  GotoClient client(clientOptions("agv_1"), vehicle);
  ASSERT_TRUE(pumpBoth(client, [&] { return client.connected(); }));
  server_.reset();
  client.sendArrived(ArrivedReport{1, 1});  // to a scheduler that is gone
  options_.port = port;
  options_.session_epoch = "second";
  start();
  ASSERT_TRUE(pumpBoth(client, [&] { return server_->connected("agv_1") && vehicle.log.size() == 3; }));
  EXPECT_EQ(vehicle.log, (std::vector<std::string>{"connected fresh", "disconnected", "connected fresh"}));
  EXPECT_EQ(client.unacknowledged(), 0u) << "reports for the old scheduler are dropped";
  EXPECT_TRUE(handler_.arrived.empty());
}

TEST_F(GotoClientServerTest, AnUnknownVehicleIsRefusedWithBackOff)
{
  start();
  Vehicle vehicle;
  GotoClient client(clientOptions("ghost"), vehicle);
  pumpBoth(client, [&] { return vehicle.refusals >= 3; });
  EXPECT_GE(vehicle.refusals, 3u);
  EXPECT_FALSE(client.connected());
  EXPECT_DOUBLE_EQ(client.reconnectDelay(), 0.1);
  EXPECT_TRUE(vehicle.log.empty());
}

TEST_F(GotoClientServerTest, ManyVehiclesAtOnce)
{
  start();
  std::vector<std::unique_ptr<Vehicle>> vehicles;
  std::vector<std::unique_ptr<GotoClient>> clients;
  for (int i = 0; i < 12; ++i)
  {
    const std::string id = "v" + std::to_string(i);
    handler_.known.insert(id);
    vehicles.push_back(std::make_unique<Vehicle>());
    clients.push_back(std::make_unique<GotoClient>(clientOptions(id), *vehicles.back()));
  }
  auto pollAll = [&]
  {
    for (auto& client : clients)
      client->poll(steadyNow());
  };
  ASSERT_TRUE(pumpUntil(
    [&]
    {
      pollAll();
      for (auto& client : clients)
        if (!client->connected())
          return false;
      return true;
    }));
  for (int i = 0; i < 12; ++i)
    server_->send("v" + std::to_string(i), command(static_cast<GotoNodeId>(i)));
  ASSERT_TRUE(pumpUntil(
    [&]
    {
      pollAll();
      for (std::size_t i = 0; i < vehicles.size(); ++i)
        if (vehicles[i]->gotos.size() == 1 && vehicles[i]->log.size() == 1)
        {
          clients[i]->sendArrived(ArrivedReport{vehicles[i]->gotos[0].first, vehicles[i]->gotos[0].second.node});
          vehicles[i]->log.push_back("arrived sent");
        }
      return handler_.arrived.size() == 12;
    }));
  std::set<GotoNodeId> nodes;
  for (const ArrivedReport& report : handler_.arrived)
    nodes.insert(report.node);
  EXPECT_EQ(nodes.size(), 12u);
}

TEST_F(GotoClientServerTest, AVehicleWithTheWrongKeyIsRefused)
{
  start();
  Vehicle vehicle;
  GotoClientOptions options = clientOptions("agv_1");
  options.key[0] ^= 1;
  GotoClient client(options, vehicle);
  pumpBoth(client, [&] { return vehicle.refusals >= 2; });
  EXPECT_GE(vehicle.refusals, 2u);
  EXPECT_EQ(vehicle.refusal.rfind("authentication failed for vehicle agv_1", 0), 0u) << vehicle.refusal;
  EXPECT_FALSE(client.connected());
  EXPECT_FALSE(server_->connected("agv_1"));
}

TEST_F(GotoClientServerTest, AHijackerNeitherTakesNorStallsTheSession)
{
  start();
  Vehicle vehicle;
  GotoClient client(clientOptions("agv_1"), vehicle);
  ASSERT_TRUE(pumpBoth(client, [&] { return client.connected() && server_->connected("agv_1"); }));
  GotoKey stolen_guess = kFleetKey;
  stolen_guess[31] ^= 0x80;
  const std::size_t kGotos = 30;
  for (std::size_t i = 0; i < kGotos; ++i)
  {
    ASSERT_EQ(server_->send("agv_1", command(static_cast<GotoNodeId>(100 + i))), i + 1);
    // Meanwhile a hijacker claims agv_1, in turn without a proof, with a wrong key, and asking to
    // resume the real session (whose id it may have seen on the wire).
    auto hijacker = connect();
    std::string nonce;
    ASSERT_TRUE(pumpUntil(
      [&]
      {
        client.poll(steadyNow());
        std::string line;
        while (nonce.empty() && hijacker->nextLine(line))
          if (line.rfind("0 CHALLENGE ", 0) == 0)
            nonce = line.substr(line.find(" nonce=") + 7);
        return !nonce.empty();
      },
      {hijacker.get()}));
    std::string hello = "0 HELLO version=2 vehicle=agv_1";
    if (i % 3 == 1)
      hello += " proof=" + helloProof(deriveVehicleKey(stolen_guess, "agv_1"), nonce, "agv_1", "", "");
    if (i % 3 == 2)
      hello += " session=test-1 last_seq=" + std::to_string(i + 1) + " proof=" +
               helloProof(deriveVehicleKey(stolen_guess, "agv_1"), nonce, "agv_1", "test-1", std::to_string(i + 1));
    hijacker->write(hello + "\n");
    // The real vehicle gets this GOTO while the hijacker is being refused.
    ASSERT_TRUE(pumpUntil(
      [&]
      {
        client.poll(steadyNow());
        return vehicle.gotos.size() == i + 1 && hijacker->closed();
      },
      {hijacker.get()}))
      << "GOTO " << i + 1;
    std::string line;
    bool refused = false;
    while (hijacker->nextLine(line))
      refused = refused || line.rfind("0 REFUSED reason=authentication%20failed%20for%20vehicle%20agv_1", 0) == 0;
    EXPECT_TRUE(refused) << hello;
  }
  for (std::size_t i = 0; i < kGotos; ++i)
  {
    EXPECT_EQ(vehicle.gotos[i].first, i + 1);
    EXPECT_EQ(vehicle.gotos[i].second.node, 100 + i);
  }
  // One session all along: never dropped, never taken over, everything acknowledged.
  EXPECT_EQ(vehicle.log, std::vector<std::string>{"connected fresh"});
  EXPECT_EQ(handler_.log, std::vector<std::string>{"connected agv_1 fresh"});
  EXPECT_TRUE(pumpBoth(client, [&] { return server_->unacknowledged("agv_1") == 0; }));
  client.sendArrived(ArrivedReport{kGotos, static_cast<GotoNodeId>(100 + kGotos - 1)});
  EXPECT_TRUE(pumpBoth(client, [&] { return handler_.arrived.size() == 1; }));
}

TEST(GotoClientOptionsTest, InvalidOptionsAreNamed)
{
  GotoClientOptions options;
  EXPECT_EQ(options.validate().rfind("vehicle_id:", 0), 0u);
  options.vehicle_id = "agv_1";
  EXPECT_EQ(options.validate().rfind("key:", 0), 0u) << "no key, no HELLO";
  options.key = deriveVehicleKey(kFleetKey, "agv_1");
  EXPECT_EQ(options.validate(), "");
  options.reconnect_max_s = 0.1;
  EXPECT_EQ(options.validate().rfind("reconnect_max_s:", 0), 0u);
  Vehicle vehicle;
  EXPECT_THROW(GotoClient(GotoClientOptions(), vehicle), std::invalid_argument);
}

TEST(GotoServerSetupTest, ABusyPortThrows)
{
  GotoServerOptions options;
  options.port = 0;
  Recorder handler;
  GotoServer first(kFleetKey, handler, options);
  options.port = first.port();
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::runtime_error);
  options.address = "not an address";
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::runtime_error);
}

TEST(GotoServerSetupTest, InvalidSettingsThrow)
{
  GotoServerOptions options;
  options.port = 0;
  Recorder handler;
  options.heartbeat_period_s = options.heartbeat_timeout_s;
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::invalid_argument);
  options.heartbeat_period_s = 1.0;
  EXPECT_THROW(GotoServer(GotoKey{}, handler, options), std::invalid_argument) << "a zero fleet key";
  options.max_line_bytes = 10;
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::invalid_argument);
  options.max_line_bytes = 4096;
  options.heartbeat_timeout_s = 0.0;
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::invalid_argument);
  options.heartbeat_timeout_s = 3.0;
  options.port = 70000;
  EXPECT_THROW(GotoServer(kFleetKey, handler, options), std::invalid_argument);
}

}  // namespace
}  // namespace goto_protocol
