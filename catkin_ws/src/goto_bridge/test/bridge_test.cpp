#include <gtest/gtest.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <goto_protocol/server.h>

#include "fake_vehicle.h"
#include "goto_bridge/bridge.h"

namespace goto_bridge
{
namespace
{
namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;
using goto_protocol::GotoPoint;

/// The fleet key of these tests, and a key file holding it.
const goto_protocol::GotoKey kFleetKey = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 16,
                                          17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32};

/// A key file with key in the test's temporary directory; its path.
std::string writeKeyFile(const std::string& name, const goto_protocol::GotoKey& key)
{
  const std::string path =
    ::testing::TempDir() + "goto_bridge_test_" + std::to_string(::getpid()) + "_" + name + ".key";
  std::ofstream(path) << goto_protocol::keyHex(key) << "\n";
  return path;
}

double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The scheduler's side: goto_protocol's GotoServer, recording what the vehicle reports.
class Scheduler : public goto_protocol::GotoServerHandler
{
public:
  explicit Scheduler(int port = 0)
  {
    goto_protocol::GotoServerOptions options;
    options.port = port;
    server = std::make_unique<goto_protocol::GotoServer>(kFleetKey, *this, options);
  }

  bool knownVehicle(const std::string& vehicle) override { return vehicle == "agv_1"; }
  void onConnected(const std::string&, bool resumed) override { events.push_back(resumed ? "resumed" : "new"); }
  void onDisconnected(const std::string&, const std::string&) override { events.push_back("disconnected"); }
  std::string onArrived(const std::string&, const goto_protocol::ArrivedReport& r) override
  {
    reports.push_back("ARRIVED " + std::to_string(r.goto_seq) + " node " + std::to_string(r.node));
    return "";
  }
  std::string onLifted(const std::string&, const goto_protocol::LiftedReport& r) override
  {
    reports.push_back("LIFTED " + std::to_string(r.lift_seq) + (r.ok ? " ok" : " failed: " + r.reason));
    return "";
  }
  void onPose(const std::string&, const goto_protocol::PoseReport&) override { ++poses; }
  void onFault(const std::string&, const goto_protocol::FaultReport& r) override
  {
    reports.push_back("FAULT " + r.code + ": " + r.text);
  }

  std::uint64_t go(goto_protocol::GotoNodeId node, std::vector<GotoPoint> path, bool stop = false,
                   double yaw = std::nan(""))
  {
    goto_protocol::MoveCommand c;
    c.node = node;
    c.path = std::move(path);
    c.x = c.path.back().x;
    c.y = c.path.back().y;
    c.yaw = yaw;
    c.stop = stop;
    std::string error;
    const std::uint64_t seq = server->send("agv_1", c, &error);
    EXPECT_NE(seq, 0u) << error;
    return seq;
  }
  std::uint64_t lift(bool up)
  {
    goto_protocol::LiftCommand c;
    c.up = up;
    return server->send("agv_1", c);
  }

  std::unique_ptr<goto_protocol::GotoServer> server;
  std::vector<std::string> reports;
  std::vector<std::string> events;
  int poses = 0;
};

BridgeParams bridgeParams(unsigned short port)
{
  BridgeParams p;
  p.link.vehicle_id = "agv_1";
  p.fleet_key_file = writeKeyFile("fleet", kFleetKey);
  p.link.port = port;
  p.link.reconnect_min_s = 0.1;
  p.link.reconnect_max_s = 0.4;
  p.pose_period_s = 0.1;
  return p;
}

/// Polls scheduler, bridge and vehicle until done() or the (wall) timeout; false on timeout.
bool runUntil(Scheduler* scheduler, Bridge& bridge, FakeVehicle& vehicle, const std::function<bool()>& done,
              double timeout_s = 10.0)
{
  const double end = steadyNow() + timeout_s;
  while (steadyNow() < end)
  {
    const double now = steadyNow();
    if (scheduler != nullptr)
      scheduler->server->poll(now);
    vehicle.advance(now);
    bridge.poll(now);
    if (done())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

TEST(BridgeTest, ExecutesGotosAndLiftsInOrder)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  // Two arcs to a station, a pick, two arcs to a truck with a heading, a drop.
  scheduler.go(12, {{0, 0}, {1, 0}});
  scheduler.go(17, {{1, 0}, {1, 1}}, true);
  scheduler.lift(true);
  scheduler.go(20, {{1, 1}, {2, 1}});
  scheduler.go(21, {{2, 1}, {2, 2}}, false, 1.5708);
  scheduler.lift(false);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.reports.size() >= 6; }));
  const std::vector<std::string> expected{"ARRIVED 1 node 12", "ARRIVED 2 node 17", "LIFTED 3 ok",
                                          "ARRIVED 4 node 20", "ARRIVED 5 node 21", "LIFTED 6 ok"};
  EXPECT_EQ(scheduler.reports, expected);
  EXPECT_EQ(vehicle.lifts, (std::vector<bool>{true, false}));
  // It stopped at the station and at the truck only: each pair of GOTOs was driven as one path.
  EXPECT_EQ(vehicle.stops, 2);
  ASSERT_FALSE(vehicle.paths.empty());
  EXPECT_TRUE(vehicle.paths.back().precise == false);
  EXPECT_NEAR(vehicle.paths.back().final_yaw, 1.5708, 1e-9);
  EXPECT_GT(scheduler.poses, 0);
  EXPECT_NEAR(vehicle.driven, 4.0, 1e-6);
}

TEST(BridgeTest, ConnectsWithItsOwnKeyFile)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  BridgeParams params = bridgeParams(scheduler.server->port());
  params.fleet_key_file = "";
  params.key_file = writeKeyFile("agv_1", goto_protocol::deriveVehicleKey(kFleetKey, "agv_1"));
  Bridge bridge(params, vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  scheduler.go(12, {{0, 0}, {1, 0}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return !scheduler.reports.empty(); }));
  EXPECT_EQ(scheduler.reports, (std::vector<std::string>{"ARRIVED 1 node 12"}));
}

TEST(BridgeTest, AnotherVehiclesKeyIsRefused)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  BridgeParams params = bridgeParams(scheduler.server->port());
  params.fleet_key_file = "";
  params.key_file = writeKeyFile("agv_2", goto_protocol::deriveVehicleKey(kFleetKey, "agv_2"));
  Bridge bridge(params, vehicle);
  EXPECT_FALSE(runUntil(
    &scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }, 1.0));
  EXPECT_TRUE(scheduler.events.empty());
}

TEST(BridgeTest, KeyFileErrorsNameTheFile)
{
  FakeVehicle vehicle;
  BridgeParams params = bridgeParams(7373);
  params.fleet_key_file = ::testing::TempDir() + "goto_bridge_test_no_such.key";
  std::remove(params.fleet_key_file.c_str());
  try
  {
    Bridge bridge(params, vehicle);
    FAIL() << "a missing key file was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("fleet_key_file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(params.fleet_key_file), std::string::npos) << e.what();
  }
}

TEST(BridgeTest, AGotoArrivingOnTheMoveExtendsThePathWithoutStopping)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  vehicle.speed = 1.0;
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  scheduler.go(1, {{0, 0}, {1, 0}, {2, 0}});
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return vehicle.here().x > 1.0; }));
  scheduler.go(2, {{2, 0}, {2, 1}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.reports.size() >= 2; }));
  EXPECT_EQ(scheduler.reports, (std::vector<std::string>{"ARRIVED 1 node 1", "ARRIVED 2 node 2"}));
  EXPECT_EQ(vehicle.stops, 1);
  ASSERT_EQ(vehicle.paths.size(), 2u);
  // The second path starts where the vehicle was, not back at the first GOTO's start.
  EXPECT_GT(vehicle.paths[1].points.front().x, 1.0);
  EXPECT_TRUE(vehicle.paths[1].precise);
  EXPECT_NEAR(vehicle.driven, 3.0, 1e-6);
}

TEST(BridgeTest, ALiftThatFailsIsReportedWithItsReason)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  vehicle.fail_lift = "no pallet here";
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  scheduler.lift(true);
  scheduler.go(5, {{0, 0}, {1, 0}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.reports.size() >= 2; }));
  EXPECT_EQ(scheduler.reports, (std::vector<std::string>{"LIFTED 1 failed: no pallet here", "ARRIVED 2 node 5"}));
}

TEST(BridgeTest, APathFailureIsAFaultAndDropsTheQueue)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  vehicle.fail_path_at = 0.5;
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  scheduler.go(1, {{0, 0}, {1, 0}}, true);
  scheduler.lift(true);
  scheduler.go(2, {{1, 0}, {2, 0}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return !scheduler.reports.empty(); }));
  // Give the bridge time to (wrongly) go on with the queue.
  runUntil(
    &scheduler, bridge, vehicle, [] { return false; }, 0.3);
  EXPECT_EQ(scheduler.reports, (std::vector<std::string>{"FAULT obstacle: blocked for good"}));
  EXPECT_TRUE(vehicle.lifts.empty());
  EXPECT_EQ(vehicle.paths.size(), 1u);
  EXPECT_EQ(bridge.queued(), 0u);
  // It acts again on the next command.
  scheduler.go(3, {{0.5, 0}, {0.5, 1}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.reports.size() >= 2; }));
  EXPECT_EQ(scheduler.reports.back(), "ARRIVED 4 node 3");
}

TEST(BridgeTest, ALinkDropResumesWithoutLostOrRepeatedReports)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  vehicle.speed = 1.0;
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
  scheduler.go(1, {{0, 0}, {0.5, 0}});
  scheduler.go(2, {{0.5, 0}, {1.0, 0}}, true);
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return vehicle.here().x > 0.2; }));

  // The link breaks mid-path; the scheduler grants more meanwhile.
  bridge.client().disconnect("test: cable pulled");
  const double dropped_at = steadyNow();
  ASSERT_FALSE(bridge.connected());
  scheduler.server->poll(steadyNow());
  scheduler.go(3, {{1.0, 0}, {1.0, 1.0}}, true);
  scheduler.lift(true);
  // Without a link the vehicle finishes what it has (both GOTOs, reports queued) and starts nothing new.
  double reconnected_at = -1.0;
  ASSERT_TRUE(runUntil(nullptr, bridge, vehicle, [&] { return vehicle.stops == 1; }));
  EXPECT_FALSE(bridge.connected());
  EXPECT_EQ(vehicle.paths.size(), 1u);
  EXPECT_GE(bridge.client().unacknowledged(), 2u);
  EXPECT_TRUE(scheduler.reports.empty());

  // A command can only arrive over a session, and it is the bridge's poll that takes it in.
  bool started_offline = false;
  ASSERT_TRUE(runUntil(&scheduler, bridge, vehicle,
                       [&]
                       {
                         if (reconnected_at < 0.0 && bridge.connected())
                           reconnected_at = steadyNow();
                         if (reconnected_at < 0.0 && vehicle.paths.size() > 1)
                           started_offline = true;
                         return scheduler.reports.size() >= 4;
                       }));
  // A while longer, in which a repeated report would show.
  runUntil(
    &scheduler, bridge, vehicle, [] { return false; }, 0.3);
  const std::vector<std::string> expected{"ARRIVED 1 node 1", "ARRIVED 2 node 2", "ARRIVED 3 node 3", "LIFTED 4 ok"};
  EXPECT_EQ(scheduler.reports, expected);
  EXPECT_EQ(scheduler.events, (std::vector<std::string>{"new", "disconnected", "resumed"}));
  EXPECT_EQ(vehicle.paths.size(), 2u);
  EXPECT_FALSE(started_offline);
  EXPECT_GT(reconnected_at, dropped_at);
  // Poses are sequenced too and one goes out every 0.1 s, so one may be in flight at any instant: what must
  // hold is that everything gets acknowledged, not that nothing is in flight when we look.
  EXPECT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return bridge.client().unacknowledged() == 0; }));
  EXPECT_NEAR(vehicle.driven, 2.0, 1e-6);
}

TEST(BridgeTest, ANewSessionDropsTheOldCommands)
{
  auto scheduler = std::make_unique<Scheduler>();
  const unsigned short port = scheduler->server->port();
  FakeVehicle vehicle;
  vehicle.speed = 0.5;
  Bridge bridge(bridgeParams(port), vehicle);
  ASSERT_TRUE(runUntil(scheduler.get(), bridge, vehicle, [&] { return scheduler->server->connected("agv_1"); }));
  scheduler->go(1, {{0, 0}, {5, 0}}, true);
  scheduler->lift(true);
  ASSERT_TRUE(runUntil(scheduler.get(), bridge, vehicle, [&] { return vehicle.moving(); }));
  // The scheduler restarts: it knows no session, so the vehicle's resume becomes a new session.
  scheduler.reset();
  scheduler = std::make_unique<Scheduler>(port);
  ASSERT_TRUE(runUntil(scheduler.get(), bridge, vehicle, [&] { return scheduler->server->connected("agv_1"); }));
  runUntil(
    scheduler.get(), bridge, vehicle, [] { return false; }, 0.3);
  EXPECT_EQ(vehicle.stop_calls, 1);
  EXPECT_FALSE(vehicle.moving());
  EXPECT_TRUE(vehicle.lifts.empty());
  EXPECT_TRUE(scheduler->reports.empty());
  EXPECT_GT(scheduler->poses, 0);
}

/// A scheduler that speaks raw lines on a non-blocking socket, to go silent at will.
class RawScheduler
{
public:
  RawScheduler() : acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)), socket_(io_)
  {
    acceptor_.non_blocking(true);
  }
  unsigned short port() const { return acceptor_.local_endpoint().port(); }

  /// Accepts a waiting connection (dropping the current one); true if one was accepted.
  bool accept()
  {
    tcp::socket next(io_);
    error_code ec;
    acceptor_.accept(next, ec);
    if (ec)
      return false;
    socket_ = std::move(next);
    socket_.non_blocking(true);
    in_.clear();
    return true;
  }
  void write(const std::string& line) { asio::write(socket_, asio::buffer(line + "\n")); }
  /// Complete lines received so far (without '\n').
  std::vector<std::string> read()
  {
    char buffer[4096];
    error_code ec;
    std::size_t n;
    while ((n = socket_.read_some(asio::buffer(buffer), ec)) > 0 && !ec)
      in_.append(buffer, n);
    std::vector<std::string> lines;
    std::size_t end;
    while ((end = in_.find('\n')) != std::string::npos)
    {
      lines.push_back(in_.substr(0, end));
      in_.erase(0, end + 1);
    }
    return lines;
  }

private:
  asio::io_context io_;
  tcp::acceptor acceptor_;
  tcp::socket socket_;
  std::string in_;
};

TEST(BridgeTest, ASilentSchedulerTimesOutAndTheSessionResumes)
{
  RawScheduler raw;
  FakeVehicle vehicle;
  vehicle.speed = 5.0;  // done before the link times out: the reports go out and their ACKs never come
  BridgeParams params = bridgeParams(raw.port());
  params.link.heartbeat_period_s = 0.2;
  params.link.heartbeat_timeout_s = 0.6;
  params.pose_period_s = 100.0;  // one POSE per session: the seqs below stay predictable
  Bridge bridge(params, vehicle);
  std::vector<std::string> lines;
  auto collect = [&](const std::string& prefix)
  {
    return runUntil(nullptr, bridge, vehicle,
                    [&]
                    {
                      for (const std::string& line : raw.read())
                        lines.push_back(line);
                      for (const std::string& line : lines)
                        if (line.rfind(prefix, 0) == 0)
                          return true;
                      return false;
                    });
  };
  const std::string nonce = "00112233445566778899aabbccddeeff";
  const goto_protocol::GotoKey key = goto_protocol::deriveVehicleKey(kFleetKey, "agv_1");
  ASSERT_TRUE(runUntil(nullptr, bridge, vehicle, [&] { return raw.accept(); }));
  raw.write("0 CHALLENGE version=2 nonce=" + nonce);
  ASSERT_TRUE(collect("0 HELLO"));
  EXPECT_EQ(lines.front(),
            "0 HELLO version=2 vehicle=agv_1 proof=" + goto_protocol::helloProof(key, nonce, "agv_1", "", ""));
  raw.write("0 WELCOME version=2 session=s1");
  raw.write("1 GOTO node=9 x=0.5 y=0 yaw=nan path=0,0;0.5,0 stop=1");
  raw.write("2 GOTO node=10 x=1 y=0 yaw=nan path=0.5,0;1,0 stop=1");
  ASSERT_TRUE(collect("3 ARRIVED"));
  EXPECT_EQ(vehicle.stops, 2);
  // Now the scheduler says nothing: the bridge gives the link up after its timeout and reconnects,
  // asking to resume with the last command it processed.
  lines.clear();
  ASSERT_TRUE(runUntil(nullptr, bridge, vehicle, [&] { return raw.accept(); }));
  raw.write("0 CHALLENGE version=2 nonce=" + nonce);
  ASSERT_TRUE(collect("0 HELLO"));
  EXPECT_EQ(lines.front(), "0 HELLO version=2 vehicle=agv_1 session=s1 last_seq=2 proof=" +
                             goto_protocol::helloProof(key, nonce, "agv_1", "s1", "2"));
  // Resuming: the scheduler had processed the POSE (vehicle seq 1) only; the rest is resent, in order.
  lines.clear();
  raw.write("0 WELCOME version=2 session=s1 resume=1");
  ASSERT_TRUE(collect("3 ARRIVED"));
  std::vector<std::string> data;
  for (const std::string& line : lines)
    if (line.rfind("0 ", 0) != 0 && line.find(" POSE ") == std::string::npos)
      data.push_back(line);
  EXPECT_EQ(data, (std::vector<std::string>{"2 ARRIVED goto=1 node=9", "3 ARRIVED goto=2 node=10"}));
  EXPECT_EQ(vehicle.paths.size(), 2u);
}

TEST(BridgeTest, ConnectsOnlyOnceTheVehicleIsReady)
{
  Scheduler scheduler;
  FakeVehicle vehicle;
  vehicle.is_ready = false;
  Bridge bridge(bridgeParams(scheduler.server->port()), vehicle);
  runUntil(
    &scheduler, bridge, vehicle, [] { return false; }, 0.3);
  EXPECT_EQ(scheduler.server->connectionCount(), 0u);
  EXPECT_FALSE(bridge.connected());
  vehicle.is_ready = true;
  EXPECT_TRUE(runUntil(&scheduler, bridge, vehicle, [&] { return scheduler.server->connected("agv_1"); }));
}

TEST(BridgeTest, InvalidParamsThrow)
{
  FakeVehicle vehicle;
  BridgeParams p;
  EXPECT_THROW(Bridge(p, vehicle), std::invalid_argument);
}

}  // namespace
}  // namespace goto_bridge
