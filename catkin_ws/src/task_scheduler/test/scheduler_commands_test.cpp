// TaskScheduler against a recording link: missions drive a vehicle command by command, and a vehicle
// that starts a new session (it forgot its commands) gets the ones under way again.
#include <gtest/gtest.h>

#include <functional>

#include <cstdint>
#include <string>
#include <vector>

#include "scheduler_fixtures.h"
#include "task_scheduler/task_scheduler.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::CountingListener;
using testing::Line;

struct RecordingLink : VehicleLink
{
  struct Sent
  {
    std::uint64_t ref;
    bool lift;
    bool up;
    GotoCommand command;
  };
  std::uint64_t sendGoto(const GotoCommand& command) override
  {
    sent.push_back({++last, false, false, command});
    return last;
  }
  std::uint64_t sendLift(const std::string& vehicle, bool up) override
  {
    GotoCommand none;
    none.vehicle = vehicle;
    sent.push_back({++last, true, up, none});
    return last;
  }
  std::uint64_t last = 0;
  std::vector<Sent> sent;
};

/// Answers every command the vehicle has been sent, in order, until nothing is outstanding (or until says so);
/// the lifts succeed. Returns how many commands it answered.
std::size_t serveAll(TaskScheduler& scheduler, RecordingLink& link, std::size_t& answered, double& now,
                     const std::function<bool()>& until = {})
{
  const std::size_t start = answered;
  while (answered < link.sent.size() && !(until && until()))
  {
    const RecordingLink::Sent sent = link.sent[answered++];
    now += 1.0;
    if (sent.lift)
      scheduler.onLifted("agv_1", sent.ref, true, "", now);
    else
      scheduler.onArrived("agv_1", sent.ref, now);
  }
  return answered - start;
}

/// One vehicle at its dock, given one mission.
class SchedulerCommands : public ::testing::Test
{
protected:
  SchedulerCommands() : scheduler(line.graph, SchedulerParams{}, link, listener, [](int) { return true; })
  {
    scheduler.addVehicle("agv_1", line.dock, 0.0);
    scheduler.assign("agv_1", {7, line.loading, line.truck}, 0.0);
  }
  Line line;
  RecordingLink link;
  CountingListener listener;
  TaskScheduler scheduler;
};

TEST_F(SchedulerCommands, DeliversAMissionCommandByCommand)
{
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.picked, 1);
  EXPECT_EQ(listener.delivered, 1);
  EXPECT_EQ(listener.failed, 0);
  EXPECT_NEAR(scheduler.reports(now).front().distance_m, 16.0, 1e-9);  // dock -> station -> truck
}

TEST_F(SchedulerCommands, NewSessionResendsTheCommandsUnderWayAndIgnoresTheOldOnes)
{
  ASSERT_FALSE(link.sent.empty());
  const std::vector<RecordingLink::Sent> before = link.sent;

  // The vehicle restarts: it drops everything, its old arrival reports never come.
  scheduler.setOnline("agv_1", false, 1.0);
  scheduler.setOnline("agv_1", true, 2.0);
  scheduler.resendCommands("agv_1", 2.0);
  ASSERT_EQ(link.sent.size(), 2 * before.size());
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    const RecordingLink::Sent& again = link.sent[before.size() + i];
    EXPECT_GT(again.ref, before.back().ref);
    EXPECT_EQ(again.lift, before[i].lift);
    EXPECT_EQ(again.command.node, before[i].command.node);
    EXPECT_EQ(again.command.path.size(), before[i].command.path.size());
    EXPECT_EQ(again.command.stop, before[i].command.stop);
  }

  // A late report on an old reference changes nothing; the new ones finish the mission.
  scheduler.onArrived("agv_1", before.front().ref, 3.0);
  EXPECT_EQ(link.sent.size(), 2 * before.size());
  double now = 3.0;
  std::size_t answered = before.size();
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.picked, 1);
  EXPECT_EQ(listener.delivered, 1);
}

TEST_F(SchedulerCommands, NewSessionDuringALiftSendsTheLiftAgain)
{
  double now = 0.0;
  std::size_t answered = 0;
  // Answer the GOTOs until the lift up is sent, and leave it unanswered.
  while (answered < link.sent.size() && !link.sent[answered].lift)
  {
    now += 1.0;
    scheduler.onArrived("agv_1", link.sent[answered++].ref, now);
  }
  ASSERT_LT(answered, link.sent.size());
  ASSERT_TRUE(link.sent[answered].lift && link.sent[answered].up);
  const std::uint64_t old_lift = link.sent[answered].ref;
  const std::size_t count = link.sent.size();
  scheduler.resendCommands("agv_1", now);
  ASSERT_EQ(link.sent.size(), count + 1);
  EXPECT_TRUE(link.sent.back().lift && link.sent.back().up);
  scheduler.onLifted("agv_1", old_lift, true, "", now);
  EXPECT_EQ(listener.picked, 0);  // the old lift's answer belongs to no command
  answered = count;
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.picked, 1);
  EXPECT_EQ(listener.delivered, 1);
}

/// Vehicles drive back to their docks after their work (no resting at the truck).
SchedulerParams homeAfterWork()
{
  SchedulerParams params;
  params.tpg_rest_at_work = false;
  return params;
}

TEST(SchedulerSpurs, DrivesOutOfADockOnAShortSpurAndBackIn)
{
  // Docks on 0.8 m spurs: each dock and its spur one resource, entered straight from its junction.
  const testing::GraphBuilder row = testing::dockRowLayout(3, 2.2, 0.8);
  RecordingLink link;
  CountingListener listener;
  TaskScheduler scheduler(row.graph(), homeAfterWork(), link, listener, [](int) { return true; });
  const map_processing::NodeId dock = row.id("D2");
  scheduler.addVehicle("agv_1", dock, 0.0);
  scheduler.assign("agv_1", {3, row.id("S"), row.id("T")}, 0.0);
  ASSERT_FALSE(link.sent.empty());
  // Out of the dock: along its spur to its junction, in one command.
  const GotoCommand& out = link.sent.front().command;
  EXPECT_EQ(out.node, row.id("J2"));
  ASSERT_GE(out.path.size(), 2u);
  EXPECT_NEAR(map_processing::distance(out.path.front(), row.graph().node(dock).position), 0.0, 1e-9);
  EXPECT_NEAR(map_processing::distance(out.path.back(), row.graph().node(row.id("J2")).position), 0.0, 1e-9);
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.picked, 1);
  EXPECT_EQ(listener.delivered, 1);
  // Home again (no new mission came): the last command drives from the junction along the spur into the
  // dock and stops there.
  scheduler.poke(now);
  serveAll(scheduler, link, answered, now);
  ASSERT_FALSE(link.sent.back().lift);
  const GotoCommand& in = link.sent.back().command;
  EXPECT_EQ(in.node, dock);
  EXPECT_TRUE(in.stop);
  EXPECT_NEAR(map_processing::distance(in.path.front(), row.graph().node(row.id("J2")).position), 0.0, 1e-9);
  EXPECT_NEAR(map_processing::distance(in.path.back(), row.graph().node(dock).position), 0.0, 1e-9);
  EXPECT_TRUE(scheduler.supervisor().routeDone("agv_1"));
}

TEST(SchedulerSpurs, DoesNotTurnBackBesideAParkedDock)
{
  // Docks 0.8 m off the lane: turning back at their junctions would sweep a parked vehicle. A vehicle
  // driving home westwards past them gets a mission to a station behind it, in the east.
  testing::GraphBuilder row = testing::dockRowLayout(3, 2.2, 0.8);
  row.node("S2", 7.4, -2.5, map_processing::NodeKind::Loading);
  row.arc("E", "S2");
  RecordingLink link;
  CountingListener listener;
  TaskScheduler scheduler(row.graph(), homeAfterWork(), link, listener, [](int) { return true; });
  ASSERT_FALSE(scheduler.physical().mayTurnBack(row.id("J2")));
  scheduler.addVehicle("agv_1", row.id("D1"), 0.0);
  scheduler.assign("agv_1", {1, row.id("S"), row.id("T")}, 0.0);
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now);
  ASSERT_EQ(listener.delivered, 1);
  scheduler.poke(now);
  // Homewards: answer until it waits on the lane just east of J2, then give it the new mission.
  const map_processing::Point2 j2 = row.graph().node(row.id("J2")).position;
  bool before_j2 = false;
  while (answered < link.sent.size() && !before_j2)
  {
    const RecordingLink::Sent sent = link.sent[answered++];
    now += 1.0;
    scheduler.onArrived("agv_1", sent.ref, now);
    before_j2 = sent.command.node == row.id("J2") && !sent.command.path.empty() &&
                map_processing::distance(sent.command.path.back(), j2) > 0.5 && sent.command.path.back().x > j2.x;
  }
  ASSERT_TRUE(before_j2);
  scheduler.assign("agv_1", {2, row.id("S2"), row.id("T")}, now);
  // It enters J2 and leaves it westwards, on its way home, though the station lies east.
  bool entered = false;
  while (answered < link.sent.size() && !entered)
  {
    const RecordingLink::Sent sent = link.sent[answered++];
    now += 1.0;
    scheduler.onArrived("agv_1", sent.ref, now);
    entered = !sent.lift && map_processing::distance(sent.command.path.back(), j2) < 1e-9;
  }
  ASSERT_TRUE(entered);
  ASSERT_LT(answered, link.sent.size());
  EXPECT_LT(link.sent[answered].command.path.back().x, j2.x - 0.5);
  // And still delivers the new mission.
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.picked, 2);
  EXPECT_EQ(listener.delivered, 2);
}

TEST_F(SchedulerCommands, AReconnectWithANewSessionSendsNothingTwice)
{
  // Done and home, the link goes down; a mission comes while it is down. When the link is back with a new
  // session, the mission's first commands go out once: going online first and resending then sent them twice,
  // and the vehicle drove the path again from its end (a collision the restart sweep found).
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now);
  ASSERT_EQ(listener.delivered, 1);
  scheduler.setOnline("agv_1", false, now + 1.0);
  scheduler.assign("agv_1", {8, line.loading, line.truck}, now + 2.0);
  EXPECT_EQ(link.sent.size(), answered);  // nothing goes out while it is down
  scheduler.reconnect("agv_1", false, now + 3.0);
  ASSERT_GT(link.sent.size(), answered);
  for (std::size_t a = answered; a < link.sent.size(); ++a)  // each command once
    for (std::size_t b = a + 1; b < link.sent.size(); ++b)
      EXPECT_FALSE(!link.sent[a].lift && !link.sent[b].lift && link.sent[a].command.node == link.sent[b].command.node &&
                   link.sent[a].command.path.size() == link.sent[b].command.path.size() &&
                   map_processing::distance(link.sent[a].command.path.front(), link.sent[b].command.path.front()) <
                     1e-9)
        << "commands " << a << " and " << b << " are one";
  now += 3.0;
  serveAll(scheduler, link, answered, now);
  EXPECT_EQ(listener.delivered, 2);
}

TEST_F(SchedulerCommands, ABreakdownWithThePalletOnBoardStrandsItAndGivesTheMissionBack)
{
  // Serve up to the pick, then the vehicle reports a FAULT: retired, its pallet stranded, its later reports ignored.
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now, [&] { return listener.picked > 0; });
  ASSERT_EQ(listener.picked, 1);
  scheduler.retire("agv_1", "FAULT lift: jammed", now);
  EXPECT_EQ(listener.stranded, 1);
  EXPECT_EQ(listener.failed, 0);
  const VehicleReport report = scheduler.reports(now).front();
  EXPECT_TRUE(report.broken);
  EXPECT_EQ(report.fault, "FAULT lift: jammed");
  EXPECT_EQ(report.mission, -1);
  EXPECT_EQ(report.activity, Activity::Offline);
  EXPECT_FALSE(report.blocked_nodes.empty() && report.blocked_arcs.empty());
  const std::size_t sent = link.sent.size();
  serveAll(scheduler, link, answered, now);  // what it had been sent is never taken in
  scheduler.poke(now + 1.0);
  EXPECT_EQ(link.sent.size(), sent);
  EXPECT_EQ(listener.delivered, 0);
  EXPECT_FALSE(scheduler.awaitsReport("agv_1", link.sent.back().ref, link.sent.back().lift));
  // A mission given to it now goes straight back.
  scheduler.assign("agv_1", {8, line.loading, line.truck}, now + 2.0);
  EXPECT_EQ(listener.failed, 1);
  EXPECT_EQ(link.sent.size(), sent);
}

TEST_F(SchedulerCommands, AVehicleSilentPastTheTimeoutIsRetiredAndItsMissionGivenBack)
{
  scheduler.setOnline("agv_1", false, 1.0);
  EXPECT_FALSE(scheduler.checkSilence(100.0));
  scheduler.setOnline("agv_1", true, 110.0);  // back in time: nothing happens
  scheduler.setOnline("agv_1", false, 111.0);
  EXPECT_FALSE(scheduler.checkSilence(230.0));
  scheduler.poke(231.0);  // poke() checks too: 120 s offline
  EXPECT_TRUE(scheduler.reports(231.0).front().broken);
  EXPECT_NE(scheduler.reports(231.0).front().fault.find("breakdown_timeout_s"), std::string::npos);
  EXPECT_EQ(listener.failed, 1);  // not picked yet: the mission goes back
  EXPECT_EQ(listener.stranded, 0);
  EXPECT_FALSE(scheduler.checkSilence(1000.0));
}

TEST_F(SchedulerCommands, AFailedPickGivesTheMissionBack)
{
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now, [&] { return link.sent[answered].lift; });
  scheduler.onLifted("agv_1", link.sent[answered].ref, false, "no pallet here", now + 1.0);
  EXPECT_EQ(listener.failed, 1);
  EXPECT_EQ(listener.stranded, 0);
  EXPECT_FALSE(scheduler.reports(now + 1.0).front().broken);
}

// Found in ODE: a failed drop gave back a mission whose pallet was on board; the planner, which knew it picked,
// refused it, and the run ended one pallet short with nothing said.
TEST_F(SchedulerCommands, AFailedDropReportsThePalletStrandedNeverGivesItBackToBePickedAgain)
{
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now, [&] { return link.sent[answered].lift && !link.sent[answered].up; });
  ASSERT_EQ(listener.picked, 1);
  ASSERT_LT(answered, link.sent.size());
  scheduler.onLifted("agv_1", link.sent[answered].ref, false, "not at a truck", now + 1.0);
  EXPECT_EQ(listener.failed, 0);
  EXPECT_EQ(listener.stranded, 1);
  const VehicleReport report = scheduler.reports(now + 1.0).front();
  EXPECT_TRUE(report.broken);
  EXPECT_NE(report.fault.find("not at a truck"), std::string::npos);
  EXPECT_EQ(scheduler.holderOf(7), "");
}

TEST(SchedulerRecord, TheMissionsHeldAreWhatARestartedPlannerAdopts)
{
  // Current, then next, with their stations; once delivered, a mission is held by nobody.
  testing::GraphBuilder row = testing::dockRowLayout(2, 2.2, 0.8);
  RecordingLink link;
  CountingListener listener;
  TaskScheduler scheduler(row.graph(), SchedulerParams{}, link, listener, [](int) { return true; });
  scheduler.addVehicle("agv_1", row.id("D1"), 0.0);
  scheduler.addVehicle("agv_2", row.id("D2"), 0.0);
  EXPECT_TRUE(scheduler.heldMissions().empty());
  scheduler.assign("agv_1", {4, row.id("S"), row.id("T")}, 0.0);
  scheduler.assign("agv_1", {9, row.id("S"), row.id("T")}, 0.0);
  const std::vector<std::pair<std::string, MissionOrder>> held = scheduler.heldMissions();
  ASSERT_EQ(held.size(), 2u);
  EXPECT_EQ(held[0].first, "agv_1");
  EXPECT_EQ(held[0].second.id, 4);
  EXPECT_EQ(held[0].second.input, row.id("S"));
  EXPECT_EQ(held[0].second.output, row.id("T"));
  EXPECT_EQ(held[1].second.id, 9);
  EXPECT_EQ(scheduler.holderOf(9), "agv_1");
  EXPECT_EQ(scheduler.holderOf(5), "");
  double now = 0.0;
  std::size_t answered = 0;
  serveAll(scheduler, link, answered, now);
  ASSERT_EQ(listener.delivered, 2);
  EXPECT_EQ(scheduler.holderOf(4), "");
  EXPECT_TRUE(scheduler.heldMissions().empty());
}

/// Two vehicles on a layout of named nodes and arcs, every command answered at once in the order sent.
struct TwoVehicles
{
  TwoVehicles(testing::GraphBuilder nodes, const std::vector<std::pair<const char*, const char*>>& arcs)
    : b(withArcs(std::move(nodes), arcs)),
      scheduler(b.graph(), SchedulerParams{}, link, listener, [](int) { return true; })
  {
    scheduler.addVehicle("agv_1", b.id("D0"), 0.0);
    scheduler.addVehicle("agv_2", b.id("D1"), 0.0);
  }
  static testing::GraphBuilder withArcs(testing::GraphBuilder b,
                                        const std::vector<std::pair<const char*, const char*>>& arcs)
  {
    for (const auto& [from, to] : arcs)
      b.arc(from, to);
    return b;
  }
  /// The vehicle picks at S and delivers at truck, with every command answered; then the planner's poke.
  void deliver(const std::string& vehicle, int mission, const char* truck)
  {
    scheduler.assign(vehicle, {mission, b.id("S"), b.id(truck)}, now);
    for (int round = 0; round < 2; ++round)
    {
      while (answered < link.sent.size())
      {
        const RecordingLink::Sent sent = link.sent[answered++];
        now += 1.0;
        if (sent.lift)
          scheduler.onLifted(sent.command.vehicle, sent.ref, true, "", now);
        else
          scheduler.onArrived(sent.command.vehicle, sent.ref, now);
      }
      scheduler.poke(now);
    }
  }
  ResourceId parkingOf(const std::string& vehicle) const
  {
    return scheduler.supervisor().state().parking(scheduler.supervisor().index(vehicle));
  }
  ResourceId resourceOf(const char* node) const { return scheduler.model().nodeResource(b.id(node)); }

  testing::GraphBuilder b;
  RecordingLink link;
  CountingListener listener;
  TaskScheduler scheduler;
  double now = 0.0;
  std::size_t answered = 0;
};

TEST(SchedulerRests, AVehicleStaysAtTheTruckUntilAnotherMissionNeedsItThenGoesHome)
{
  // D0 - J0 - C - J1 - D1, station S off J0 and truck T off J1, each at a dead end.
  testing::GraphBuilder b;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("J0", 3, 0);
  b.node("C", 6, 0);
  b.node("J1", 9, 0);
  b.node("D1", 12, 0, NodeKind::Dock);
  b.node("S", 3, 3, NodeKind::Loading);
  b.node("T", 9, 3, NodeKind::Unloading);
  TwoVehicles w(b, {{"D0", "J0"}, {"J0", "C"}, {"C", "J1"}, {"J1", "D1"}, {"J0", "S"}, {"J1", "T"}});
  w.deliver("agv_1", 1, "T");
  // Delivered, it stays at the truck: its route ends there, not at its dock.
  ASSERT_EQ(w.listener.delivered, 1);
  EXPECT_TRUE(w.scheduler.supervisor().routeDone("agv_1"));
  EXPECT_EQ(w.parkingOf("agv_1"), w.resourceOf("T"));
  EXPECT_EQ(w.scheduler.supervisor().position("agv_1"), w.b.id("T"));
  // agv_2 must deliver at T: agv_1 is sent home first (no other place to rest at), then agv_2 delivers.
  w.deliver("agv_2", 2, "T");
  EXPECT_EQ(w.listener.delivered, 2);
  EXPECT_EQ(w.scheduler.supervisor().position("agv_1"), w.b.id("D0"));
  EXPECT_EQ(w.parkingOf("agv_1"), w.resourceOf("D0"));
  EXPECT_TRUE(w.scheduler.supervisor().invariantViolations().empty());
}

TEST(SchedulerRests, AVehicleMovedOnGoesToTheNearestFreePlaceNotItsFarDock)
{
  // D0 far west; station S off J0; trucks T1 and T2 off J1, 3 m from it each; D1 just east of J1.
  testing::GraphBuilder b;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("J0", 10, 0);
  b.node("J1", 14, 0);
  b.node("D1", 17, 0, NodeKind::Dock);
  b.node("S", 10, 3, NodeKind::Loading);
  b.node("T1", 14, 3, NodeKind::Unloading);
  b.node("T2", 14, -3, NodeKind::Unloading);
  TwoVehicles w(b, {{"D0", "J0"}, {"J0", "J1"}, {"J1", "D1"}, {"J0", "S"}, {"J1", "T1"}, {"J1", "T2"}});
  w.deliver("agv_1", 1, "T1");
  ASSERT_EQ(w.scheduler.supervisor().position("agv_1"), w.b.id("T1"));
  w.deliver("agv_2", 2, "T1");
  EXPECT_EQ(w.listener.delivered, 2);
  // agv_1 made room at T1 by going to T2, 6 m away, not to its dock, 17 m away.
  EXPECT_EQ(w.scheduler.supervisor().position("agv_1"), w.b.id("T2"));
  EXPECT_EQ(w.parkingOf("agv_1"), w.resourceOf("T2"));
  EXPECT_TRUE(w.scheduler.supervisor().invariantViolations().empty());
}

}  // namespace
}  // namespace task_scheduler
