#include <gtest/gtest.h>

#include <cmath>

#include "warehousim/monitor.h"
#include "warehousim/sim_world.h"

namespace warehousim
{
namespace
{
using map_processing::LaneGraph;
using map_processing::NodeKind;

/// Dock-1 (0,0) - X (10,0) - Loading-A (10,5); Dock-2 (0,-2) - X; Truck-1 (20,0) - X.
struct Line
{
  LaneGraph graph;
  NodeId dock1, dock2, cross, loading, truck;
  Line()
  {
    dock1 = graph.addNode({0, 0}, NodeKind::Dock, "Dock-1");
    dock2 = graph.addNode({0, -2}, NodeKind::Dock, "Dock-2");
    cross = graph.addNode({10, 0});
    loading = graph.addNode({10, 5}, NodeKind::Loading, "Loading-A", "A");
    truck = graph.addNode({20, 0}, NodeKind::Unloading, "Truck-1");
    graph.addArc(dock1, cross, {}, 3, false);
    graph.addArc(dock2, cross, {}, 3, false);
    graph.addArc(cross, loading, {}, 1, false);
    graph.addArc(cross, truck, {}, 3, false);
  }
};

/// Steps until the world reports an event (or gives up), returning them all.
std::vector<SimEvent> runUntilEvent(SimWorld& world, int max_steps = 100000)
{
  for (int k = 0; k < max_steps; ++k)
  {
    std::vector<SimEvent> events = world.step();
    if (!events.empty())
      return events;
  }
  return {};
}

/// Steps the world, failing at the first step after which agv_1 and agv_2 overlap.
::testing::AssertionResult keepApart(SimWorld& world, int steps)
{
  for (int k = 0; k < steps; ++k)
  {
    world.step();
    if (overlap(world.footprint(0), world.footprint(1)))
      return ::testing::AssertionFailure() << "agv_1 and agv_2 overlap at t=" << world.now();
  }
  return ::testing::AssertionSuccess();
}

TEST(SimWorldTest, DrivesAtNominalSpeed)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 1);
  world.goTo(0, {line.cross, {{10, 0}}, false, 7});
  const std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, SimEvent::Kind::Arrived);
  EXPECT_EQ(events[0].node, line.cross);
  EXPECT_EQ(events[0].ref, 7u);
  EXPECT_NEAR(events[0].time, 10.0 / params.speed, 2 * params.step_s);
  EXPECT_NEAR(world.distance(0), 10.0, 1e-9);
  EXPECT_EQ(world.lastNode(0), line.cross);
}

TEST(SimWorldTest, TurnsInPlaceAtTheYawRate)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 1);
  world.goTo(0, {line.cross, {{10, 0}}, false, 1});
  runUntilEvent(world);
  const double before = world.now();
  world.goTo(0, {line.loading, {{10, 5}}, true, 2});  // a quarter turn, then 5 m
  const std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time - before, (M_PI / 2) / params.yaw_rate + 5.0 / params.speed, 3 * params.step_s);
}

TEST(SimWorldTest, WithAccelerationAStraightRunCostsWhatSpeedingUpAndBrakingLose)
{
  // From a standstill to a stop: v / a more than at full speed all the way (half of v / a speeding up, half
  // braking); a quarter turn in place with yaw_accel costs yaw_rate / yaw_accel more than at full rate.
  Line line;
  SimParams params;
  params.accel = 0.5;
  params.yaw_accel = 2.0;
  SimWorld world(line.graph, params, 1);
  world.goTo(0, {line.cross, {{10, 0}}, false, 1});
  std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time, 10.0 / params.speed + params.speed / params.accel, 4 * params.step_s);
  const double before = world.now();
  world.goTo(0, {line.loading, {{10, 5}}, true, 2});
  events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time - before,
              (M_PI / 2) / params.yaw_rate + params.yaw_rate / params.yaw_accel + 5.0 / params.speed +
                params.speed / params.accel,
              6 * params.step_s);
}

TEST(SimWorldTest, WithAccelerationItBrakesForTheEndOfWhatItWasSentNotForAPathQueuedBehind)
{
  // Two paths of 5 m queued at once drive as one 10 m run; sent the second only on arriving, it stops between.
  Line line;
  SimParams params;
  params.accel = 0.5;
  SimWorld queued(line.graph, params, 1);
  queued.goTo(0, {line.cross, {{5, 0}}, false, 1});
  queued.goTo(0, {line.cross, {{10, 0}}, false, 2});
  runUntilEvent(queued);
  runUntilEvent(queued);
  SimWorld apart(line.graph, params, 1);
  apart.goTo(0, {line.cross, {{5, 0}}, false, 1});
  runUntilEvent(apart);
  apart.goTo(0, {line.cross, {{10, 0}}, false, 2});
  runUntilEvent(apart);
  EXPECT_NEAR(queued.now(), 10.0 / params.speed + params.speed / params.accel, 4 * params.step_s);
  EXPECT_NEAR(apart.now(), 10.0 / params.speed + 2 * params.speed / params.accel, 4 * params.step_s);
}

TEST(SimWorldTest, ABendBelowTheTurnThresholdIsDrivenAtTheBendSpeed)
{
  // A 0.3 rad bend halfway along 10 m: with turn_threshold 0.6 it is driven through, braking to bend_speed at
  // the corner (more than the straight run, less than stopping and turning in place there).
  Line line;
  SimParams params;
  params.accel = 0.5;
  params.turn_threshold = 0.6;
  params.bend_angle = 0.15;
  params.bend_speed = 0.2;
  const map_processing::Point2 corner{5, 0}, end{5 + 5 * std::cos(0.3), 5 * std::sin(0.3)};
  SimWorld bend(line.graph, params, 1);
  bend.goTo(0, {line.cross, {corner, end}, false, 1});
  runUntilEvent(bend);
  const double straight = 10.0 / params.speed + params.speed / params.accel;
  // Braking from 0.5 to 0.2 m/s and back loses (0.5 - 0.2)^2 / (0.5 a) s.
  EXPECT_NEAR(bend.now(), straight + 0.09 / (0.5 * params.accel) / 2, 6 * params.step_s);
  EXPECT_GT(bend.now(), straight + 2 * params.step_s);
  EXPECT_NEAR(bend.distance(0), 10.0, 1e-6);
}

TEST(SimWorldTest, PicksWaitsForProductionAndDelivers)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 1);
  world.lift(0, true, 1);  // at a dock: refused, with the reason
  std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_FALSE(events[0].ok);
  EXPECT_EQ(events[0].reason, "no pallet here");

  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, true, 2});
  runUntilEvent(world);
  world.lift(0, true, 3);
  events = runUntilEvent(world);
  ASSERT_TRUE(events[0].ok);
  EXPECT_EQ(events[0].pallet_type, "A");
  EXPECT_TRUE(world.loaded(0));
  world.goTo(0, {line.truck, {{10, 0}, {20, 0}}, true, 4});
  runUntilEvent(world);
  world.lift(0, false, 5);
  events = runUntilEvent(world);
  ASSERT_TRUE(events[0].ok);
  ASSERT_EQ(world.deliveries().size(), 1u);
  EXPECT_EQ(world.deliveries()[0].truck, "Truck-1");
  EXPECT_FALSE(world.loaded(0));

  // Back for a second pallet: it appears production_delay_s after the first was taken.
  const double taken = world.deliveries()[0].time;  // later than the pick, which is what matters
  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, true, 6});
  runUntilEvent(world);
  world.lift(0, true, 7);
  events = runUntilEvent(world);
  ASSERT_TRUE(events[0].ok);
  EXPECT_GT(events[0].time, taken);
}

TEST(SimWorldTest, ALoadedVehicleIsAsLargeAsItsLoadAndTheOneBehindStopsShortOfIt)
{
  // A 1.2 x 0.8 m pallet on the 0.762 x 0.635 m vehicle: while it carries one, its footprint is the pallet's, for the
  // monitor and for the bumper of the one behind.
  Line line;
  SimParams params;
  params.load_length = 1.2;
  params.load_width = 0.8;
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, true, 1});
  runUntilEvent(world);
  EXPECT_DOUBLE_EQ(world.footprint(0).length, 0.762);
  world.lift(0, true, 2);
  ASSERT_TRUE(runUntilEvent(world)[0].ok);
  EXPECT_DOUBLE_EQ(world.footprint(0).length, 1.2);
  EXPECT_DOUBLE_EQ(world.footprint(0).width, 0.8);
  EXPECT_DOUBLE_EQ(world.footprint(1).length, 0.762);  // the empty one
  EXPECT_DOUBLE_EQ(world.footprint(1).width, 0.635);
  // It drives back and on towards the truck, and stops on the way; the empty one follows it from Dock-1.
  world.goTo(0, {line.truck, {{10, 5}, {10, 0}, {15, 0}}, false, 3});
  runUntilEvent(world);
  world.goTo(1, {line.truck, {{0, 0}, {10, 0}, {15, 0}}, false, 4});
  ASSERT_TRUE(keepApart(world, 4000));
  const double gap = world.footprint(0).pose.x - world.footprint(1).pose.x;
  EXPECT_GE(gap, 0.5 * (1.2 + 0.762));
  EXPECT_LT(gap, 0.5 * (1.2 + 0.762) + params.following_gap + 0.1);
}

TEST(SimWorldTest, LoweringAwayFromATruckIsRefused)
{
  Line line;
  SimWorld world(line.graph, SimParams(), 1);
  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, true, 1});
  runUntilEvent(world);
  world.lift(0, true, 2);
  runUntilEvent(world);
  world.goTo(0, {line.cross, {{10, 0}}, false, 3});
  runUntilEvent(world);
  world.lift(0, false, 4);
  const std::vector<SimEvent> events = runUntilEvent(world);
  EXPECT_FALSE(events[0].ok);
  EXPECT_EQ(events[0].reason, "not at a truck");
  EXPECT_TRUE(world.loaded(0));
}

TEST(SimWorldTest, AVehicleStopsBehindTheOneAhead)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  // agv_1 waits at the crossing; agv_2 drives up behind it along the same line and must stop short.
  world.goTo(0, {line.cross, {{10, 0}}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.cross, {{0, 0}, {10, 0}}, false, 2});
  for (int k = 0; k < 2000; ++k)
    world.step();
  const double gap = map_processing::distance(world.footprint(0).pose.position(), world.footprint(1).pose.position());
  EXPECT_GE(gap, params.vehicle_length);
  EXPECT_LT(gap, params.vehicle_length + params.following_gap + 0.1);
  EXPECT_FALSE(overlap(world.footprint(0), world.footprint(1)));
}

TEST(SimWorldTest, AFollowerKeepsClearOfTheOneAheadRoundABend)
{
  // agv_1 stops at the crossing; agv_2 closes up behind it; then agv_1 turns left there towards the station and
  // drives off, agv_2 after it on the same lane: while the one ahead turns and its rear swings across the lane,
  // and while it still reaches across it, the follower waits.
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.cross, {{0, 0}, {10, 0}}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.cross, {{0, -2}, {0, 0}, {10, 0}}, false, 2});
  for (int k = 0; k < 2000; ++k)
    world.step();
  ASSERT_LT(map_processing::distance(world.footprint(0).pose.position(), world.footprint(1).pose.position()),
            params.vehicle_length + params.following_gap + 0.1);
  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, false, 3});
  world.goTo(1, {line.loading, {{10, 0}, {10, 5}}, false, 4});
  ASSERT_TRUE(keepApart(world, 4000));
  EXPECT_NEAR(world.footprint(1).pose.y, 5.0 - params.vehicle_length - params.following_gap, 0.1);
}

TEST(SimWorldTest, AVehicleTurningAwayDrivesUpToItsNodeBehindTheOneAhead)
{
  // agv_1 stops 1.1 m beyond the crossing; agv_2 arrives 10 cm short of it, then is sent round the corner to the
  // station. The bumper must not hold it short of the crossing, where it turns away from the one ahead: the
  // supervisor granted the crossing and waits for it to clear (generated hall 148 stuck for good that way).
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.truck, {{0, 0}, {11.1, 0}}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.cross, {{0, -2}, {0, 0}, {9.9, 0}}, false, 2});
  runUntilEvent(world);
  world.goTo(1, {line.loading, {{10, 0}, {10, 5}}, false, 3});
  const std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].ref, 3u);
  EXPECT_FALSE(overlap(world.footprint(0), world.footprint(1)));
  // Going straight on, it keeps the whole gap.
  world.goTo(1, {line.cross, {{10, 0}}, false, 4});
  runUntilEvent(world);
  world.goTo(1, {line.truck, {{20, 0}}, false, 5});
  for (int k = 0; k < 2000; ++k)
    world.step();
  EXPECT_NEAR(world.footprint(1).pose.x, 11.1 - params.vehicle_length - params.following_gap, 0.1);
}

TEST(SimWorldTest, AFollowerStopsBehindOneBeyondABendOfExactlyFortyFiveDegrees)
{
  // Generated lanes bend by exactly 45 degrees. agv_1 stops 0.6 m beyond such a bend; agv_2 comes up behind it on
  // a path whose corner lies 2 mm off agv_1's (each command's path is its own), so only the rule for a vehicle
  // ahead in about our direction can stop it, and at exactly 45 degrees that rule must still count
  // (generated hall 12, a slow vehicle ahead: a collision).
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  const double bend = M_PI / 4 + 1e-8;  // 45 degrees as a computed geometry gives it
  const map_processing::Point2 beyond{4 + 0.6 * std::cos(bend), -0.6 * std::sin(bend)};
  world.goTo(0, {line.truck, {{0, 0}, {4, 0}, beyond}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.truck, {{0, -2}, {0, 0.002}, {4, 0.002}, beyond}, false, 2});
  ASSERT_TRUE(keepApart(world, 4000));
}

TEST(SimWorldTest, AFollowerStopsBehindOneBeyondAFiftyDegreeBendOnAPathOfItsOwn)
{
  // As above, but 50 degrees: too far round for the rule of a vehicle ahead in our direction. The one ahead has
  // passed a point of our path, so it is in our way all the same (generated hall 60, a slow vehicle ahead).
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  const double bend = 50.0 * M_PI / 180.0;
  const map_processing::Point2 beyond{4 + 0.6 * std::cos(bend), -0.6 * std::sin(bend)};
  world.goTo(0, {line.truck, {{0, 0}, {4, 0}, beyond}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.truck, {{0, -2}, {0, 0.002}, {3.2, 0.002}, {4, 0}, beyond}, false, 2});
  ASSERT_TRUE(keepApart(world, 4000));
}

TEST(SimWorldTest, AFollowerStoppingAtItsGoalStaysOutOfTheSweepOfOneTurningAhead)
{
  // agv_2 is sent to a point 0.8 m behind agv_1, which then turns in place there to leave at a right angle.
  // Stopping at its goal, agv_2 may close up nearer than the following gap, but not into agv_1's corners'
  // sweep (generated hall 42, a slow vehicle ahead turned into the one behind).
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.cross, {{0, 0}, {5, 0}}, false, 1});
  runUntilEvent(world);
  world.goTo(1, {line.cross, {{0, -2}, {0, 0}, {4.2, 0}}, false, 2});
  for (int k = 0; k < 2000; ++k)
    world.step();
  const double sweep = std::hypot(params.vehicle_length, params.vehicle_width) / 2.0;
  EXPECT_GE(5.0 - world.footprint(1).pose.x, sweep + params.vehicle_length / 2.0);
  world.goTo(0, {line.loading, {{5, 0}, {5, 5}}, false, 3});
  ASSERT_TRUE(keepApart(world, 400));
}

TEST(SimWorldTest, ASlowVehicleTakesLongerAPausedOneStandsStillABrokenOneForGood)
{
  Line line;
  SimParams params;
  params.faults = "agv_1:slow=0.5,agv_2:pause=2+10";
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.cross, {{10, 0}}, false, 1});
  const std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time, 10.0 / (0.5 * params.speed), 2 * params.step_s);
  // agv_2 (at Dock-2, (0, -2)) drives from t = 20 s: all of it after its pause, which is over.
  world.goTo(1, {line.cross, {{10, 0}}, false, 2});
  for (int k = 0; k < 20; ++k)
    world.step();
  EXPECT_GT(world.distance(1), 0.0);

  SimWorld paused(line.graph, params, 2);
  paused.goTo(1, {line.cross, {{10, 0}}, false, 3});
  while (paused.now() < 2.0 - 1e-9)
    paused.step();
  const double before = paused.distance(1);
  while (paused.now() < 12.0 - 1e-9)
    paused.step();
  EXPECT_NEAR(paused.distance(1), before, 1e-9);  // stood still from 2 to 12 s
  paused.step();
  EXPECT_GT(paused.distance(1), before);

  // Broken down at 2 s: it never moves again.
  params.faults = "agv_2:break=2";
  SimWorld broken(line.graph, params, 2);
  broken.goTo(1, {line.cross, {{10, 0}}, false, 4});
  while (broken.now() < 2.0 - 1e-9)
    broken.step();
  const double at_break = broken.distance(1);
  EXPECT_GT(at_break, 0.0);
  for (int k = 0; k < 1000; ++k)
    EXPECT_TRUE(broken.step().empty());
  EXPECT_NEAR(broken.distance(1), at_break, 1e-9);
}

TEST(SimWorldTest, ARestartedVehicleForgetsItsCommandsAndJoinsAPathWhereItStands)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 2);
  world.goTo(0, {line.cross, {{0, 0}, {10, 0}}, false, 1});
  for (int k = 0; k < 20; ++k)  // 2 s at 0.5 m/s: 1 m along
    world.step();
  const double at = world.distance(0);
  ASSERT_GT(at, 0.5);
  world.restart(0);
  EXPECT_TRUE(world.still(0));
  for (int k = 0; k < 10; ++k)
    EXPECT_TRUE(world.step().empty());
  EXPECT_NEAR(world.distance(0), at, 1e-9);
  // The same path again: it goes on from where it stands, not back to the start.
  world.goTo(0, {line.cross, {{0, 0}, {10, 0}}, false, 2});
  const std::vector<SimEvent> events = runUntilEvent(world);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].ref, 2u);
  EXPECT_NEAR(world.distance(0), 10.0, 1e-6);
}

TEST(SimWorldTest, BadFaultsAreRefusedWhenTheWorldIsMade)
{
  Line line;
  SimParams params;
  params.faults = "agv_3:slow=0.5";
  EXPECT_THROW(SimWorld(line.graph, params, 2), std::invalid_argument);
}

TEST(SimWorldTest, MoreVehiclesThanDocksIsAnError)
{
  Line line;
  EXPECT_THROW(SimWorld(line.graph, SimParams(), 3), std::invalid_argument);
}

TEST(FootprintTest, OverlapOfOrientedRectangles)
{
  const Footprint a{{0, 0, 0.0}, 0.762, 0.635};
  EXPECT_TRUE(overlap(a, {{0.7, 0, 0.0}, 0.762, 0.635}));
  EXPECT_FALSE(overlap(a, {{0.8, 0, 0.0}, 0.762, 0.635}));
  EXPECT_FALSE(overlap(a, {{0, 0.7, 0.0}, 0.762, 0.635}));
  EXPECT_TRUE(overlap(a, {{0.6, 0.3, M_PI / 4}, 0.762, 0.635}));
  EXPECT_FALSE(overlap(a, {{0.9, 0.6, M_PI / 4}, 0.762, 0.635}));
}

mission_planner::MissionPlan twoGroupOrder()
{
  return mission_planner::makeMissions({mission_planner::parseTruckOrder(
    "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop>"
    "<stop id=\"2\"><pallet type=\"B\" quantity=\"1\"/></stop></truckOrder>",
    "o.xml")});
}

TEST(MonitorTest, SeesCollisionsItself)
{
  Line line;
  SimWorld world(line.graph, SimParams(), 2);
  Monitor monitor(twoGroupOrder(), 60.0);
  // agv_1 stops on the line; agv_2 crosses it right there: crossing traffic is not held back by
  // the bumper (that is the supervisor's job), so the monitor must see the crash.
  world.goTo(0, {line.cross, {{5, 0}}, false, 1});
  world.goTo(1, {line.cross, {{5, -2}, {5, 2}}, false, 1});
  for (int k = 0; k < 1000; ++k)
  {
    world.step();
    monitor.check(world, true);
  }
  EXPECT_EQ(monitor.collisions(), 1);
  EXPECT_NE(monitor.report()[0].find("collision between agv_1 and agv_2"), std::string::npos);
}

TEST(SimWorldTest, TheClockIsWholeNanosecondsAsRosTimeSeesThem)
{
  // ros::Time::toSec() of the /clock the fleet node publishes is sec + 1e-9 * nsec; the batch run must compute with
  // that very double, or a tie in the scheduler's planning breaks one way in the batch run and the other via ROS.
  Line line;
  SimWorld world(line.graph, SimParams(), 1);
  double summed = 0.0;
  for (int k = 0; k < 24388; ++k)
  {
    world.step();
    summed += SimParams().step_s;
  }
  EXPECT_EQ(world.now(), 1219.0 + 1e-9 * 400000000.0);
  EXPECT_NE(summed, world.now()) << "a sum of steps drifts in the last bits: the reason for counting nanoseconds";
}

TEST(MonitorTest, DeadlockIsNobodyMovingWithMissionsLeft)
{
  Line line;
  SimParams params;
  SimWorld world(line.graph, params, 1);
  Monitor monitor(twoGroupOrder(), 10.0);
  for (int k = 0; k < static_cast<int>(20.0 / params.step_s); ++k)
  {
    world.step();
    monitor.check(world, true);
  }
  EXPECT_EQ(monitor.deadlocks(), 1);
  monitor.finish(world);
  EXPECT_EQ(monitor.lostOrDuplicated(), 2);  // neither pallet arrived
  EXPECT_FALSE(monitor.clean());
}

TEST(MonitorTest, LoadingOrderIsCheckedFromTheOrdersNotTheScheduler)
{
  // Truck-1 must load B (stop 2) before A (stop 1); deliver A first.
  Line line;
  SimWorld world(line.graph, SimParams(), 1);
  Monitor monitor(twoGroupOrder(), 1000.0);
  world.goTo(0, {line.loading, {{10, 0}, {10, 5}}, true, 1});
  runUntilEvent(world);
  world.lift(0, true, 2);
  runUntilEvent(world);
  world.goTo(0, {line.truck, {{10, 0}, {20, 0}}, true, 3});
  runUntilEvent(world);
  world.lift(0, false, 4);
  runUntilEvent(world);
  monitor.check(world, true);
  EXPECT_EQ(monitor.orderViolations(), 1);
  EXPECT_NE(monitor.report().back().find("out of its loading order"), std::string::npos);
}

}  // namespace
}  // namespace warehousim
