// FleetLink driven as its GoTo server drives it (the handler's calls), on a host whose clock the test sets and
// whose journal is a list, with a real TaskScheduler on a dock - station - truck line: which reports are taken in
// and counted, what reaches the scheduler, what is journaled in which order, and that a replay of the journal
// decides as the live run did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scheduler_fixtures.h"
#include "task_scheduler/fleet_link.h"

namespace task_scheduler
{
namespace
{
using testing::CountingListener;
using testing::Line;

/// A host as the node is one: every input journaled with its time first and taken at that time, a check journaled
/// (before what it sent) only if it did something, every send's seq journaled after it; in a replay the seqs come
/// from the journal.
struct FakeHost : FleetLinkHost
{
  double time() const override { return input_time ? *input_time : clock; }
  void takeInput(const std::string& kind, std::vector<std::string> fields, const std::function<void()>& take) override
  {
    fields.insert(fields.begin(), journalNumber(clock));
    journal.push_back({kind, std::move(fields), ""});
    input_time = clock;
    take();
    input_time.reset();
  }
  void takeCheck(const std::string& kind, const std::function<bool()>& check) override
  {
    const std::size_t at = journal.size();
    input_time = clock;
    const bool acted = check();
    input_time.reset();
    if (acted || journal.size() > at)
      journal.insert(journal.begin() + static_cast<std::ptrdiff_t>(at), {kind, {journalNumber(clock)}, ""});
  }
  std::uint64_t takeSend(const std::function<std::uint64_t()>& send) override
  {
    if (replay)
    {
      const JournalRecord& sent = replay->take();
      EXPECT_EQ(sent.kind, "sent") << "the replay sends where the live run did";
      return sent.count(0);
    }
    const std::uint64_t seq = send();
    journal.push_back({"sent", {std::to_string(seq)}, ""});
    return seq;
  }
  void log(Level level, const std::string& text) override { logs.emplace_back(level, text); }

  /// The kinds journaled from index `from` on.
  std::vector<std::string> kinds(std::size_t from = 0) const
  {
    std::vector<std::string> out;
    for (std::size_t i = from; i < journal.size(); ++i)
      out.push_back(journal[i].kind);
    return out;
  }
  /// The seqs of the sends journaled from index `from` on, in order.
  std::vector<std::uint64_t> sent(std::size_t from = 0) const
  {
    std::vector<std::uint64_t> out;
    for (std::size_t i = from; i < journal.size(); ++i)
      if (journal[i].kind == "sent")
        out.push_back(journal[i].count(0));
    return out;
  }
  bool logged(Level level, const std::string& part) const
  {
    for (const auto& [l, text] : logs)
      if (l == level && text.find(part) != std::string::npos)
        return true;
    return false;
  }

  double clock = 0.0;
  std::optional<double> input_time;
  std::vector<JournalRecord> journal;
  std::optional<JournalCursor> replay;
  std::vector<std::pair<Level, std::string>> logs;
};

constexpr double kTolerance = 60.0;
const char* const kVehicle = "agv_1";

SchedulerParams testParams()
{
  SchedulerParams params;
  params.port = 0;  // whichever port is free: the test is the server's only caller
  return params;
}

/// One vehicle, offline at its dock until its session starts (as the node adds its fleet), behind a link on a
/// host of its own.
struct Fleet
{
  Fleet()
    : link(
        line.graph, testParams(), 0, key(), kTolerance, listener, [](int) { return true; }, sync, host)
  {
    link.scheduler().addVehicle(kVehicle, line.dock, link.now());
    link.scheduler().setOnline(kVehicle, false, link.now());
  }
  static goto_protocol::GotoKey key()
  {
    goto_protocol::GotoKey key{};
    key.fill(7);
    return key;
  }
  VehicleReport report() const { return link.scheduler().reports(link.now()).front(); }
  /// The mission, journaled and replayed as the node does its assignments.
  void assign(int mission)
  {
    host.takeInput("assign", {std::to_string(mission)},
                   [&] {
                     link.scheduler().assign(kVehicle, {mission, line.loading, line.truck}, link.now());
                   });
  }
  /// Answers, in order and as the vehicle would (lifts succeed), the commands sent from journal index `from` on,
  /// one second apart on the host's clock and the vehicle's; stops after `limit` answers. Whether each was taken.
  bool serve(std::size_t from, std::size_t limit = SIZE_MAX)
  {
    for (std::size_t answered = 0; from < host.journal.size() && answered < limit; ++from)
    {
      if (host.journal[from].kind != "sent")
        continue;
      const std::uint64_t seq = host.journal[from].count(0);
      host.clock += 1.0;
      const std::string refusal = link.scheduler().awaitsReport(kVehicle, seq, true)
                                    ? link.onLifted(kVehicle, {seq, true, "", host.clock})
                                    : link.onArrived(kVehicle, {seq, 0, host.clock});
      if (!refusal.empty())
        return false;
      ++answered;
    }
    return true;
  }

  Line line;
  CountingListener listener;
  PlannerSync sync;
  FakeHost host;
  FleetLink link;
};

/// Replays a journal into fleet as the node replays its own: each input at its record's time, each send taking
/// its seq from the next record.
void replayInto(Fleet& fleet, const std::vector<JournalRecord>& journal)
{
  fleet.host.replay.emplace(journal);
  while (!fleet.host.replay->done())
  {
    const JournalRecord& record = fleet.host.replay->take();
    fleet.host.input_time = record.number(0);
    if (record.kind == "assign")
      fleet.link.scheduler().assign(kVehicle, {static_cast<int>(record.count(1)), fleet.line.loading, fleet.line.truck},
                                    fleet.link.now());
    else
      ASSERT_TRUE(fleet.link.replay(record)) << record.kind;
    fleet.host.input_time.reset();
  }
  fleet.host.replay.reset();
}

class FleetLinkTest : public ::testing::Test
{
protected:
  /// The vehicle's session starts, and its mission comes.
  void connectAndAssign()
  {
    fleet.link.onConnected(kVehicle, false);
    fleet.assign(7);
    ASSERT_FALSE(fleet.host.sent().empty()) << "the mission sends the vehicle off";
  }
  Fleet fleet;
};

TEST_F(FleetLinkTest, OnlyTheFleetsVehiclesAreKnown)
{
  EXPECT_TRUE(fleet.link.knownVehicle(kVehicle));
  EXPECT_FALSE(fleet.link.knownVehicle("agv_2"));
  EXPECT_FALSE(fleet.link.knownVehicle(""));
}

TEST_F(FleetLinkTest, SessionsReachTheSchedulerAndTheLockStep)
{
  fleet.host.clock = 5.0;
  fleet.link.onConnected(kVehicle, false);
  EXPECT_EQ(fleet.report().activity, Activity::Idle);
  EXPECT_EQ(fleet.sync.revision(), 1u) << "the planner must see the link up";
  ASSERT_EQ(fleet.host.kinds(), std::vector<std::string>{"connect"});
  EXPECT_EQ(fleet.host.journal[0].fields, (std::vector<std::string>{"5", kVehicle, "0"}));

  fleet.link.onDisconnected(kVehicle, "heartbeat timeout");
  EXPECT_EQ(fleet.report().activity, Activity::Offline);
  EXPECT_EQ(fleet.sync.revision(), 2u);
  EXPECT_TRUE(fleet.host.logged(FleetLinkHost::Level::Warning, "agv_1 is offline: heartbeat timeout"));

  fleet.link.onConnected(kVehicle, true);
  EXPECT_EQ(fleet.report().activity, Activity::Idle);
  EXPECT_EQ(fleet.sync.revision(), 3u);
  EXPECT_EQ(fleet.host.kinds(), (std::vector<std::string>{"connect", "disconnect", "connect"}));
  EXPECT_EQ(fleet.host.journal[2].fields.back(), "1") << "resumed";
  EXPECT_TRUE(fleet.host.logged(FleetLinkHost::Level::Info, "agv_1 resumed its session"));
}

TEST_F(FleetLinkTest, ANewSessionIsSentTheCommandsUnderWayAgainAResumedOneNothing)
{
  connectAndAssign();
  const std::vector<std::uint64_t> first = fleet.host.sent();
  fleet.link.onDisconnected(kVehicle, "cut");
  fleet.link.onConnected(kVehicle, true);
  EXPECT_EQ(fleet.host.sent(), first) << "a resumed session kept its commands";

  fleet.link.onDisconnected(kVehicle, "cut");
  const std::size_t at = fleet.host.journal.size();
  fleet.link.onConnected(kVehicle, false);
  const std::vector<std::uint64_t> again = fleet.host.sent(at);
  EXPECT_EQ(fleet.host.journal[at].kind, "connect") << "the input first, then what it sent";
  ASSERT_EQ(again.size(), first.size());
  EXPECT_GT(again.front(), first.back());
  EXPECT_TRUE(fleet.serve(at)) << "the commands sent again are the ones under way";
  EXPECT_EQ(fleet.listener.delivered, 1);
}

TEST_F(FleetLinkTest, AReportForACommandNeverSentIsRefusedAndNotCounted)
{
  connectAndAssign();
  const std::size_t records = fleet.host.journal.size();
  const std::string goto_refusal = fleet.link.onArrived(kVehicle, {999, 0, -1.0});
  EXPECT_NE(goto_refusal.find("ARRIVED: GOTO 999 is not under way for agv_1"), std::string::npos) << goto_refusal;
  const std::string lift_refusal = fleet.link.onLifted(kVehicle, {998, true, "", -1.0});
  EXPECT_NE(lift_refusal.find("LIFTED: LIFT 998 is not under way for agv_1"), std::string::npos) << lift_refusal;
  EXPECT_EQ(fleet.link.reports(kVehicle), 0u);
  EXPECT_EQ(fleet.host.journal.size(), records) << "a refused report is not an input";
  EXPECT_TRUE(fleet.host.logged(FleetLinkHost::Level::Warning, "report of agv_1 refused: ARRIVED: GOTO 999"));

  // Nor is one for a command reported already.
  const std::uint64_t seq = fleet.host.sent().front();
  EXPECT_EQ(fleet.link.onArrived(kVehicle, {seq, 0, -1.0}), "");
  EXPECT_NE(fleet.link.onArrived(kVehicle, {seq, 0, -1.0}), "");
  EXPECT_EQ(fleet.link.reports(kVehicle), 1u);
}

TEST_F(FleetLinkTest, AReportTimeFarOffOrEarlierThanTheVehiclesLastIsRefused)
{
  fleet.host.clock = 100.0;
  connectAndAssign();
  const std::vector<std::uint64_t> sent = fleet.host.sent();
  ASSERT_GE(sent.size(), 2u);
  const std::string far = fleet.link.onArrived(kVehicle, {sent[0], 0, 100.0 + kTolerance + 1.0});
  EXPECT_NE(far.find("report_time_tolerance_s"), std::string::npos) << far;
  const std::string behind = fleet.link.onArrived(kVehicle, {sent[0], 0, 100.0 - kTolerance - 1.0});
  EXPECT_NE(behind.find("report_time_tolerance_s"), std::string::npos) << behind;
  EXPECT_EQ(fleet.link.reports(kVehicle), 0u);

  EXPECT_EQ(fleet.link.onArrived(kVehicle, {sent[0], 0, 90.0}), "");
  const std::string back = fleet.link.onArrived(kVehicle, {sent[1], 0, 89.5});
  EXPECT_NE(back.find("is before the previous report of agv_1"), std::string::npos) << back;
  EXPECT_EQ(fleet.link.reports(kVehicle), 1u);
  EXPECT_TRUE(fleet.link.scheduler().awaitsReport(kVehicle, sent[1], false)) << "the refused report changed nothing";
  EXPECT_EQ(fleet.link.onArrived(kVehicle, {sent[1], 0, 90.0}), "") << "several reports of one instant";
  EXPECT_EQ(fleet.link.reports(kVehicle), 2u);

  // A new session may be of a vehicle that restarted, its clock with it.
  fleet.link.onDisconnected(kVehicle, "cut");
  const std::size_t at = fleet.host.journal.size();
  fleet.link.onConnected(kVehicle, false);
  const std::vector<std::uint64_t> again = fleet.host.sent(at);
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(fleet.link.onArrived(kVehicle, {again[0], 0, 80.0}), "");
}

TEST_F(FleetLinkTest, AnAcceptedReportIsJournaledCountedAndItsTimeTaken)
{
  fleet.host.clock = 10.0;
  connectAndAssign();
  const std::uint64_t seq = fleet.host.sent().front();
  const std::size_t at = fleet.host.journal.size();
  EXPECT_EQ(fleet.link.onArrived(kVehicle, {seq, 0, 25.5}), "");
  EXPECT_EQ(fleet.link.reports(kVehicle), 1u);
  EXPECT_EQ(fleet.link.reports("agv_2"), 0u);
  EXPECT_EQ(fleet.link.now(), 25.5) << "a simulator's time may lead the host's";
  ASSERT_GT(fleet.host.journal.size(), at);
  EXPECT_EQ(fleet.host.journal[at].kind, "arrived");
  EXPECT_EQ(fleet.host.journal[at].fields, (std::vector<std::string>{"10", kVehicle, std::to_string(seq), "25.5"}));
  EXPECT_FALSE(fleet.link.scheduler().awaitsReport(kVehicle, seq, false)) << "the scheduler took it";
  fleet.host.clock = 30.0;
  EXPECT_EQ(fleet.link.now(), 30.0);
}

TEST_F(FleetLinkTest, TheSendsAreJournaledInOrderAfterTheInputsThatMadeThem)
{
  connectAndAssign();
  ASSERT_TRUE(fleet.serve(0));
  EXPECT_EQ(fleet.listener.picked, 1);
  EXPECT_EQ(fleet.listener.delivered, 1);
  const std::vector<std::uint64_t> sent = fleet.host.sent();
  for (std::size_t i = 0; i < sent.size(); ++i)
    EXPECT_EQ(sent[i], i + 1) << "the server's seqs, in the order sent";
  EXPECT_EQ(fleet.link.server().commandsSent(kVehicle), sent.size());
  const std::vector<std::string> kinds = fleet.host.kinds();
  EXPECT_EQ(kinds.front(), "connect");
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "lifted"), kinds.end());
  std::size_t reports = 0;
  for (const std::string& kind : kinds)
    reports += kind == "arrived" || kind == "lifted" ? 1 : 0;
  EXPECT_EQ(fleet.link.reports(kVehicle), reports);
}

TEST_F(FleetLinkTest, AFaultRetiresTheVehicleForGood)
{
  connectAndAssign();
  fleet.link.onFault(kVehicle, {"estop", "bumper hit"});
  ASSERT_EQ(fleet.host.journal.back().kind, "fault");
  EXPECT_EQ(fleet.host.journal.back().fields, (std::vector<std::string>{"0", kVehicle, "estop", "bumper hit"}));
  const VehicleReport report = fleet.report();
  EXPECT_TRUE(report.broken);
  EXPECT_EQ(report.fault, "FAULT estop: bumper hit");
  EXPECT_EQ(fleet.listener.failed, 1) << "its mission goes back to the planner";
  EXPECT_TRUE(fleet.host.logged(FleetLinkHost::Level::Error, "agv_1 reports fault estop: bumper hit"));
  EXPECT_NE(fleet.link.onArrived(kVehicle, {fleet.host.sent().front(), 0, -1.0}), "") << "its reports are ignored";
}

TEST_F(FleetLinkTest, SilencePastTheBreakdownTimeoutRetiresAndIsJournaledOnlyThen)
{
  connectAndAssign();
  fleet.host.clock = 10.0;
  fleet.link.onDisconnected(kVehicle, "cut");
  const std::size_t records = fleet.host.journal.size();
  fleet.host.clock = 10.0 + SchedulerParams{}.breakdown_timeout_s - 1.0;
  EXPECT_FALSE(fleet.link.poll(1.0));
  EXPECT_EQ(fleet.host.journal.size(), records) << "a check that did nothing is not journaled";
  EXPECT_FALSE(fleet.report().broken);

  fleet.host.clock = 10.0 + SchedulerParams{}.breakdown_timeout_s + 1.0;
  EXPECT_TRUE(fleet.link.poll(2.0)) << "the states changed";
  ASSERT_EQ(fleet.host.journal.size(), records + 1);
  EXPECT_EQ(fleet.host.journal.back().kind, "silence");
  EXPECT_TRUE(fleet.report().broken);
  EXPECT_EQ(fleet.listener.failed, 1);
}

TEST_F(FleetLinkTest, AReplayOfTheJournalDecidesAsTheLiveRunDid)
{
  fleet.host.clock = 3.0;
  connectAndAssign();
  ASSERT_TRUE(fleet.serve(0, 3));
  EXPECT_NE(fleet.link.onArrived(kVehicle, {999, 0, -1.0}), "");
  fleet.link.onDisconnected(kVehicle, "cut");
  const std::size_t at = fleet.host.journal.size();
  fleet.link.onConnected(kVehicle, false);
  ASSERT_TRUE(fleet.serve(at, 2));

  Fleet replayed;
  replayInto(replayed, fleet.host.journal);
  EXPECT_TRUE(replayed.host.journal.empty()) << "a replay journals nothing";
  EXPECT_EQ(replayed.link.reports(kVehicle), fleet.link.reports(kVehicle));
  EXPECT_EQ(replayed.link.now(), fleet.link.now());
  EXPECT_EQ(replayed.sync.revision(), fleet.sync.revision());
  EXPECT_EQ(replayed.listener.picked, fleet.listener.picked);
  const VehicleReport live = fleet.report(), again = replayed.report();
  EXPECT_EQ(again.phase, live.phase);
  EXPECT_EQ(again.activity, live.activity);
  EXPECT_EQ(again.last_node, live.last_node);
  EXPECT_EQ(again.distance_m, live.distance_m);
  EXPECT_EQ(again.granted_arcs, live.granted_arcs);
  for (const std::uint64_t seq : fleet.host.sent())
    EXPECT_EQ(replayed.link.scheduler().awaitsReport(kVehicle, seq, false),
              fleet.link.scheduler().awaitsReport(kVehicle, seq, false))
      << "GOTO " << seq;

  // The vehicle's session died with the process that held it.
  replayed.link.sessionsLost();
  ASSERT_EQ(replayed.host.kinds(), std::vector<std::string>{"disconnect"});
  EXPECT_EQ(replayed.host.journal[0].fields.back(), "the task scheduler restarted: its session is gone");
  EXPECT_EQ(replayed.report().activity, Activity::Offline);
  EXPECT_FALSE(replayed.link.replay({"assign", {"0"}, ""})) << "not one of the link's inputs";
}

}  // namespace
}  // namespace task_scheduler
