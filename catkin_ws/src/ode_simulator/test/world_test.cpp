#include <gtest/gtest.h>
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <algorithm>
#include <cmath>

#include "ode_simulator/world.h"

namespace ode_simulator
{
namespace
{
using map_processing::Floorplan;
using map_processing::LaneGraph;
using map_processing::NodeKind;

/// An empty hall of length x width metres, walls all round.
Floorplan hall(double length, double width)
{
  Floorplan plan;
  plan.source = "hall";
  plan.rooms.push_back({{0, 0}, {length, 0}, {length, width}, {0, width}});
  return plan;
}

/// A graph holding only the stations the world reads (loading stations and trucks).
LaneGraph stations(const std::vector<std::pair<NodeKind, map_processing::Point2>>& list)
{
  LaneGraph graph;
  int i = 0;
  for (const auto& [kind, p] : list)
  {
    ++i;
    if (kind == NodeKind::Loading)
      graph.addNode(p, kind, "Loading-" + std::to_string(i) + "-A", "A");
    else
      graph.addNode(p, kind, (kind == NodeKind::Unloading ? "Truck-" : "Dock-") + std::to_string(i));
  }
  return graph;
}

void run(World& world, double seconds)
{
  const int steps = static_cast<int>(std::lround(seconds / world.params().step_s));
  for (int i = 0; i < steps; ++i)
    world.step(world.params().step_s);
}

TEST(WorldTest, FullWheelSpeedGivesTwoMetresPerSecondOnFlatGround)
{
  World world(hall(40, 10), LaneGraph(), WorldParams(), {{2, 5, 0}});
  world.setWheelSpeeds(0, 20, 20);
  run(world, 3.0);
  const Twist2 twist = world.trueTwist(0);
  EXPECT_GT(twist.linear, 1.8);  // 2 m/s minus slip
  EXPECT_LE(twist.linear, 2.01);
  const Pose2 pose = world.truePose(0);
  EXPECT_NEAR(pose.y, 5.0, 0.05);
  EXPECT_NEAR(pose.yaw, 0.0, 0.02);
  EXPECT_GT(pose.x, 2.0 + 4.5);  // accelerated within about half a second
  EXPECT_TRUE(world.takeCollisions().empty()) << "wheel-floor contacts are not collisions";
}

TEST(WorldTest, SetTwistClampsBothWheelsTogether)
{
  World world(hall(40, 10), LaneGraph(), WorldParams(), {{2, 5, 0}});
  world.setTwist(0, {5.0, 0.0});  // beyond 2 m/s: clamped
  run(world, 2.0);
  EXPECT_LE(world.trueTwist(0).linear, 2.01);
  EXPECT_GT(world.trueTwist(0).linear, 1.8);
  EXPECT_NEAR(world.truePose(0).yaw, 0.0, 0.02);
}

TEST(WorldTest, TurnInPlaceTurnsWithoutMoving)
{
  World world(hall(10, 10), LaneGraph(), WorldParams(), {{5, 5, 0}});
  world.setTwist(0, {0.0, 1.0});
  run(world, 1.0);
  const Pose2 pose = world.truePose(0);
  EXPECT_NEAR(std::hypot(pose.x - 5.0, pose.y - 5.0), 0.0, 0.05);
  EXPECT_GT(pose.yaw, 0.7);  // about 1 rad after the spin-up
  EXPECT_LT(pose.yaw, 1.05);
  EXPECT_NEAR(world.trueTwist(0).angular, 1.0, 0.1);
}

TEST(WorldTest, VehicleDrivenIntoAWallStopsAndTheContactIsReported)
{
  const WorldParams params;
  World world(hall(10, 10), LaneGraph(), params, {{7, 5, 0}});
  world.setWheelSpeeds(0, 10, 10);
  run(world, 5.0);
  const Pose2 pose = world.truePose(0);
  EXPECT_LT(pose.x, 10.0 - 0.5 * params.chassis_length_m + 0.02);
  EXPECT_GT(pose.x, 10.0 - 0.5 * params.chassis_length_m - 0.1);
  EXPECT_NEAR(world.trueTwist(0).linear, 0.0, 0.05);
  EXPECT_TRUE(world.inContact(0));
  const std::vector<Collision> collisions = world.takeCollisions();
  ASSERT_EQ(collisions.size(), 1u) << "one contact episode, reported once";
  EXPECT_TRUE(collisions[0].wall);
  EXPECT_EQ(collisions[0].vehicle, 0u);
  EXPECT_NEAR(collisions[0].x, 10.0, 0.1);
  EXPECT_GT(collisions[0].time, 2.4);  // 2.6 m at 1 m/s
  EXPECT_LT(collisions[0].time, 3.0);
}

TEST(WorldTest, TwoVehiclesDrivenIntoEachOtherProduceACollisionEvent)
{
  World world(hall(20, 10), LaneGraph(), WorldParams(), {{6, 5, 0}, {10, 5, M_PI}});
  world.setWheelSpeeds(0, 8, 8);
  world.setWheelSpeeds(1, 8, 8);
  run(world, 3.0);
  const std::vector<Collision> collisions = world.takeCollisions();
  ASSERT_FALSE(collisions.empty());
  EXPECT_FALSE(collisions[0].wall);
  EXPECT_EQ(collisions[0].vehicle, 0u);
  EXPECT_EQ(collisions[0].other, 1u);
  EXPECT_NEAR(collisions[0].x, 8.0, 0.2);
  EXPECT_LT(world.truePose(1).x - world.truePose(0).x, 0.762 + 0.05);
}

TEST(WorldTest, TheClosestApproachIsTheLeastGapBetweenTwoFootprints)
{
  // Side by side 3 m apart (2.365 m between the 0.635 m wide chassis), and a third turned 45 degrees 1.8 m ahead of
  // the first: the corner of the turned one comes closest to the first's front.
  World world(hall(20, 10), LaneGraph(), WorldParams(), {{5, 4, 0}, {5, 7, 0}, {6.8, 4, M_PI / 4}});
  run(world, 0.1);
  const Approach& a = world.closestApproach();
  const double corner = 0.5 * std::hypot(0.762, 0.635) * std::cos(M_PI / 4 - std::atan2(0.635, 0.762));
  EXPECT_NEAR(a.gap, 1.8 - 0.381 - corner, 0.01);
  EXPECT_EQ(a.vehicle, 0u);
  EXPECT_EQ(a.other, 2u);
  // Driven into each other: 0, and it stays the least.
  World crash(hall(20, 10), LaneGraph(), WorldParams(), {{6, 5, 0}, {10, 5, M_PI}});
  crash.setWheelSpeeds(0, 8, 8);
  crash.setWheelSpeeds(1, 8, 8);
  run(crash, 3.0);
  EXPECT_EQ(crash.closestApproach().gap, 0.0);
  EXPECT_NEAR(crash.closestApproach().x, 8.0, 0.2);
}

TEST(WorldTest, ALiftedPalletSitsCentredAndAlignedAndCountsInTheClosestApproach)
{
  // A vehicle 0.15 m off the station's centre and turned 30 degrees lifts the 1.2 x 0.8 m pallet: it sits centred on
  // the chassis, its length along the vehicle's (the footprint the lanes and the scheduler are made for).
  // A second one stands beside it, 1.6 m across their headings.
  const double yaw = M_PI / 6;
  const LaneGraph graph = stations({{NodeKind::Loading, {5, 5}}});
  World world(hall(20, 10), graph, WorldParams(),
              {{5.15, 5, yaw}, {5.15 - 1.6 * std::sin(yaw), 5 + 1.6 * std::cos(yaw), yaw}});
  run(world, 0.01);
  const double before = world.closestApproach().gap;
  world.lift(0, true);
  run(world, WorldParams().lift_time_s + 0.1);
  ASSERT_TRUE(world.liftState(0).loaded);
  const std::vector<PalletView> pallets = world.pallets();
  const auto carried = std::find_if(pallets.begin(), pallets.end(), [](const PalletView& p) { return p.carried; });
  ASSERT_NE(carried, pallets.end());
  EXPECT_NEAR(carried->box.x, world.truePose(0).x, 0.01);
  EXPECT_NEAR(carried->box.y, world.truePose(0).y, 0.01);
  EXPECT_NEAR(carried->box.yaw, world.truePose(0).yaw, 0.01);
  EXPECT_DOUBLE_EQ(carried->box.length, 1.2);
  EXPECT_DOUBLE_EQ(carried->box.width, 0.8);
  // Before: the chassis, 1.6 - 0.635 m apart; then the pallet reaches 0.4 m to the side instead of 0.3175 m.
  EXPECT_NEAR(before, 1.6 - 0.635, 0.01);
  EXPECT_NEAR(world.closestApproach().gap, 1.6 - 0.5 * (0.8 + 0.635), 0.01);
}

TEST(WorldTest, LiftAttachesAPalletAndATruckCountsIt)
{
  WorldParams params;
  params.production_delay_s = 1.0;
  const LaneGraph graph = stations({{NodeKind::Loading, {5, 5}}, {NodeKind::Unloading, {8, 5}}});
  World world(hall(20, 10), graph, params, {{5, 5, 0}, {12, 5, 0}});
  std::vector<PalletEvent> events = world.takePalletEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, PalletEvent::Kind::Produced);
  EXPECT_EQ(events[0].pallet_type, "A");

  // Lifting where no pallet is: refused, reported, the lift comes back down.
  world.lift(1, true);
  EXPECT_TRUE(world.liftState(1).busy);
  run(world, params.lift_time_s + 0.1);
  std::vector<LiftResult> results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].vehicle, 1u);
  EXPECT_FALSE(results[0].ok);
  EXPECT_EQ(results[0].reason, "no pallet here");
  EXPECT_FALSE(world.liftState(1).up);
  EXPECT_FALSE(world.liftState(1).loaded);

  // Lifting under the pallet attaches it; a second command while the lift travels is refused at once.
  world.lift(0, true);
  world.lift(0, false);
  results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].reason, "lift busy");
  run(world, params.lift_time_s + 0.1);
  results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok) << results[0].reason;
  EXPECT_TRUE(world.liftState(0).loaded);
  EXPECT_TRUE(world.liftState(0).up);
  EXPECT_EQ(world.liftState(0).pallet_type, "A");
  events = world.takePalletEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, PalletEvent::Kind::Picked);
  EXPECT_EQ(events[0].vehicle, 0u);

  // Lowering outside a truck: refused, the pallet stays on the lift.
  world.lift(0, false);
  run(world, params.lift_time_s + 0.1);
  results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].ok);
  EXPECT_EQ(results[0].reason, "not at a truck");
  EXPECT_TRUE(world.liftState(0).loaded);

  // The station produces the next pallet production_delay_s after the pick.
  events = world.takePalletEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, PalletEvent::Kind::Produced);
  EXPECT_NEAR(events[0].time, (params.lift_time_s + 0.1) + params.lift_time_s + params.production_delay_s, 0.02);

  // Drive to the truck with the pallet on, stop, hand it over.
  world.setWheelSpeeds(0, 5, 5);
  while (world.truePose(0).x < 7.95 && world.time() < 30.0)
    world.step(params.step_s);
  world.setWheelSpeeds(0, 0, 0);
  run(world, 1.0);
  EXPECT_NEAR(world.truePose(0).x, 8.0, params.truck_tolerance_m);
  EXPECT_EQ(world.pallets().size(), 2u);  // the carried one and the new one at the station
  world.lift(0, false);
  run(world, params.lift_time_s + 0.1);
  results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok) << results[0].reason;
  EXPECT_FALSE(world.liftState(0).loaded);
  EXPECT_FALSE(world.liftState(0).up);
  ASSERT_EQ(world.deliveries().size(), 1u);
  EXPECT_EQ(world.deliveries()[0].truck, "Truck-2");
  EXPECT_EQ(world.deliveries()[0].pallet_type, "A");
  EXPECT_GT(world.deliveries()[0].time, 10.0);
  events = world.takePalletEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, PalletEvent::Kind::Delivered);
  EXPECT_EQ(events[0].station, "Truck-2");
  EXPECT_EQ(world.pallets().size(), 1u);
  EXPECT_TRUE(world.takeCollisions().empty());
}

TEST(WorldTest, LoweringAnEmptyLiftIsRefused)
{
  World world(hall(10, 10), stations({{NodeKind::Unloading, {5, 5}}}), WorldParams(), {{5, 5, 0}});
  world.lift(0, false);
  run(world, world.params().lift_time_s + 0.1);
  const std::vector<LiftResult> results = world.takeLiftResults();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].ok);
  EXPECT_EQ(results[0].reason, "not carrying a pallet");
  EXPECT_TRUE(world.deliveries().empty());
}

TEST(WorldTest, VehicleDrivesUnderAPalletOnTheFloor)
{
  World world(hall(20, 10), stations({{NodeKind::Loading, {6, 5}}}), WorldParams(), {{3, 5, 0}});
  world.setWheelSpeeds(0, 10, 10);
  run(world, 6.0);
  EXPECT_GT(world.truePose(0).x, 8.0);
  EXPECT_TRUE(world.takeCollisions().empty());
}

/// Distance driven in `seconds` from standstill at full wheel speed.
double distanceFromStandstill(double pallet_mass, double seconds)
{
  WorldParams params;
  params.pallet_mass_kg = pallet_mass;
  params.lift_time_s = 0.0;
  World world(hall(20, 10), stations({{NodeKind::Loading, {3, 5}}}), params, {{3, 5, 0}});
  world.lift(0, true);
  run(world, 0.1);
  EXPECT_TRUE(world.liftState(0).loaded);
  world.setWheelSpeeds(0, 20, 20);
  run(world, seconds);
  return world.truePose(0).x - 3.0;
}

TEST(WorldTest, AHeavyPalletSlowsTheAcceleration)
{
  const double light = distanceFromStandstill(1.0, 0.3);
  const double heavy = distanceFromStandstill(300.0, 0.3);
  EXPECT_GT(light, heavy + 0.02) << "light " << light << " heavy " << heavy;
  EXPECT_GT(heavy, 0.0);
}

TEST(WorldTest, FullBrakeWithAHeavyPalletKeepsTheChassisOnItsWheels)
{
  WorldParams params;
  params.pallet_mass_kg = 300.0;
  params.lift_time_s = 0.0;
  World world(hall(40, 10), stations({{NodeKind::Loading, {3, 5}}}), params, {{3, 5, 0}});
  const double level = world.chassis(0).z;
  world.lift(0, true);
  run(world, 0.1);
  ASSERT_TRUE(world.liftState(0).loaded);
  world.setWheelSpeeds(0, 20, 20);
  run(world, 3.0);
  EXPECT_GT(world.trueTwist(0).linear, 1.8);
  world.setWheelSpeeds(0, 0, 0);
  double highest = 0.0;
  for (int i = 0; i < 400; ++i)
  {
    world.step(params.step_s);
    highest = std::max(highest, std::fabs(world.chassis(0).z - level));
  }
  EXPECT_LT(highest, 0.02) << "the chassis pitched";
  EXPECT_NEAR(world.trueTwist(0).linear, 0.0, 0.01);
  EXPECT_TRUE(world.liftState(0).loaded);
  EXPECT_TRUE(world.takeCollisions().empty());
}

TEST(WorldTest, WheelOdometryFollowsTheTruePoseOnACurve)
{
  World world(hall(20, 20), LaneGraph(), WorldParams(), {{5, 5, 0.5}});
  world.setTwist(0, {1.0, 0.3});
  run(world, 4.0);
  const Pose2 truth = world.truePose(0), odom = world.odomPose(0);
  // The odometry frame is the start pose.
  const double dx = truth.x - 5.0, dy = truth.y - 5.0;
  const double c = std::cos(0.5), s = std::sin(0.5);
  EXPECT_NEAR(odom.x, c * dx + s * dy, 0.05);
  EXPECT_NEAR(odom.y, -s * dx + c * dy, 0.05);
  EXPECT_NEAR(odom.yaw, truth.yaw - 0.5, 0.03);
  EXPECT_NEAR(world.odomTwist(0).linear, 1.0, 0.05);
  EXPECT_GT(std::hypot(dx, dy), 3.0);
}

TEST(WorldTest, SameInputsGiveTheSameTrajectory)
{
  const Floorplan plan = hall(20, 10);
  World a(plan, LaneGraph(), WorldParams(), {{3, 3, 0}, {8, 3, M_PI}});
  World b(plan, LaneGraph(), WorldParams(), {{3, 3, 0}, {8, 3, M_PI}});
  for (World* w : {&a, &b})
  {
    w->setTwist(0, {1.5, 0.2});
    w->setTwist(1, {1.0, -0.1});
  }
  // Interleaved: the worlds must not share state (ODE's global random generator).
  for (int i = 0; i < 1000; ++i)
  {
    a.step(a.params().step_s);
    b.step(b.params().step_s);
    if (i == 500)
    {
      a.setWheelSpeeds(0, -5, 5);
      b.setWheelSpeeds(0, -5, 5);
    }
  }
  for (std::size_t v = 0; v < 2; ++v)
  {
    EXPECT_EQ(a.truePose(v).x, b.truePose(v).x);
    EXPECT_EQ(a.truePose(v).y, b.truePose(v).y);
    EXPECT_EQ(a.truePose(v).yaw, b.truePose(v).yaw);
    EXPECT_EQ(a.odomPose(v).x, b.odomPose(v).x);
  }
  EXPECT_EQ(a.takeCollisions().size(), b.takeCollisions().size());
}

TEST(WorldTest, LaserSeesTheWallAhead)
{
  WorldParams params;
  params.laser_beams = 91;
  World world(hall(10, 10), LaneGraph(), params, {{5, 5, 0}, {5, 7, 0}});
  const Scan scan = world.scan(0);
  ASSERT_EQ(scan.ranges.size(), 91u);
  EXPECT_NEAR(scan.ranges[45], 5.0, 0.01);  // straight ahead: the wall at x = 10
  // 90 degrees left: the other vehicle's chassis side, 2 m minus half its width.
  const int left = static_cast<int>(std::lround((M_PI / 2 - scan.angle_min) / scan.angle_increment));
  EXPECT_NEAR(scan.ranges[left], 2.0 - 0.5 * params.chassis_width_m, 0.02);
  EXPECT_NEAR(scan.ranges[0], 5.0 / std::cos(M_PI / 4), 0.01);  // -135 degrees: the corner (0, 0)
  params.laser_range_m = 3.0;
  World short_range(hall(10, 10), LaneGraph(), params, {{5, 5, 0}});
  EXPECT_GT(short_range.scan(0).ranges[45], 3.0);  // out of range
}

TEST(WorldTest, VehiclesStandStillAtTheDocksOfARealMap)
{
  const Floorplan plan = map_processing::readFloorplan(ODE_SIMULATOR_MAPS "/vmac2011.mif");
  const LaneGraph graph = map_processing::buildLaneGraph(plan, map_processing::GraphParams());
  const std::vector<Pose2> docks = startPoses(graph, 0);
  ASSERT_EQ(docks.size(), graph.stations(NodeKind::Dock).size());
  const auto dock1 = graph.node(graph.stations(NodeKind::Dock)[0]).position;
  EXPECT_EQ(docks[0].x, dock1.x);
  EXPECT_EQ(docks[0].y, dock1.y);
  World world(plan, graph, WorldParams(), docks);
  EXPECT_FALSE(world.walls().empty());
  run(world, 2.0);
  for (std::size_t v = 0; v < world.vehicleCount(); ++v)
  {
    EXPECT_NEAR(world.truePose(v).x, docks[v].x, 0.01);
    EXPECT_NEAR(world.truePose(v).y, docks[v].y, 0.01);
  }
  EXPECT_TRUE(world.takeCollisions().empty()) << "a vehicle at its dock touches nothing";
  EXPECT_EQ(world.takePalletEvents().size(), graph.stations(NodeKind::Loading).size());

  const std::vector<Pose2> many = startPoses(graph, 64);
  ASSERT_EQ(many.size(), 64u);
  World crowded(plan, graph, WorldParams(), many);
  run(crowded, 0.5);
  EXPECT_TRUE(crowded.takeCollisions().empty()) << "extra vehicles start apart and clear of walls";
  EXPECT_THROW(startPoses(graph, 100000), std::invalid_argument);
}

TEST(WorldTest, InvalidParametersAreRejected)
{
  WorldParams params;
  params.wheel_track_m = 2.0;
  EXPECT_THROW(World(hall(10, 10), LaneGraph(), params, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ode_simulator
