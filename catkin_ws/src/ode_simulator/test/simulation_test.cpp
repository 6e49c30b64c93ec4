#include "ode_simulator/simulation.h"

#include <gtest/gtest.h>
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <cmath>
#include <functional>
#include <vector>

namespace ode_simulator
{
namespace
{
/// two_rooms: four docks (a vehicle at each), three loading stations, two trucks.
NodeParams twoRooms()
{
  NodeParams params;
  params.map = ODE_SIMULATOR_MAPS "/two_rooms.mif";
  return params;
}

/// The lane graph map_processing would publish for this world: its map, built for its vehicle and pallet.
map_processing::LaneGraph lanesFor(const NodeParams& params)
{
  map_processing::GraphParams lanes;
  lanes.vehicle_length = params.world.chassis_length_m;
  lanes.vehicle_width = params.world.chassis_width_m;
  lanes.load_length = params.world.pallet_length_m;
  lanes.load_width = params.world.pallet_width_m;
  return map_processing::buildLaneGraph(map_processing::readFloorplan(params.map), lanes);
}

/// Steps until simulated time reaches t, handing each step's outputs to look.
void runUntil(Simulation& sim, double t, const std::function<void(const Outputs&)>& look = {})
{
  while (sim.time() < t - 1e-9)
  {
    const Outputs out = sim.step();
    if (look)
      look(out);
  }
}

double speed(const Simulation& sim, std::size_t v)
{
  return std::fabs(sim.world().trueTwist(v).linear);
}

TEST(SimulationTest, TheWatchdogStopsAVehicleWhoseCommandIsOlderThanTheTimeout)
{
  Simulation sim(twoRooms(), lanesFor(twoRooms()));
  const double timeout = sim.params().world.cmd_vel_timeout_s;
  sim.start();
  EXPECT_FALSE(sim.command(0, {std::nan(""), 0.0})) << "not finite: ignored";
  // Commands every 0.2 s keep it going for 2 s.
  for (int i = 0; i < 10; ++i)
  {
    ASSERT_TRUE(sim.command(0, {0.5, 0.0}));
    runUntil(sim, sim.time() + 0.2);
  }
  EXPECT_NEAR(sim.world().trueTwist(0).linear, 0.5, 0.05);
  // Then silence: it drives on until the timeout, and stops after it.
  ASSERT_TRUE(sim.command(0, {0.5, 0.0}));
  const double sent = sim.time();
  runUntil(sim, sent + timeout - 0.02);
  EXPECT_NEAR(sim.world().trueTwist(0).linear, 0.5, 0.05);
  runUntil(sim, sent + timeout + 0.5);
  EXPECT_LT(speed(sim, 0), 0.01);
  const Pose2 stopped = sim.world().truePose(0);
  runUntil(sim, sim.time() + 1.0);
  EXPECT_NEAR(sim.world().truePose(0).x, stopped.x, 0.005);
  EXPECT_NEAR(sim.world().truePose(0).y, stopped.y, 0.005);
  EXPECT_LT(speed(sim, 1), 0.01) << "a vehicle never commanded stands";
}

TEST(SimulationTest, LiftAnswersAreReportedInCommandOrderWhenALaterOneIsAnsweredFirst)
{
  Simulation sim(twoRooms(), lanesFor(twoRooms()));
  sim.start();
  const LiftReport& initial = sim.liftReport(0);
  EXPECT_EQ(initial.command_count, 0u);
  EXPECT_TRUE(initial.lift.ok);
  EXPECT_FALSE(initial.lift.busy);
  // At a dock, where no pallet is: the first is refused when the lift has risen, lift_time_s later; the second,
  // sent while the lift travels, is refused by the World at once.
  sim.lift(0, true);
  sim.lift(0, true);
  std::vector<std::pair<double, LiftReport>> reports;
  runUntil(sim, sim.params().world.lift_time_s + 0.1,
           [&](const Outputs& out)
           {
             for (const LiftReport& r : out.lift_reports)
               reports.emplace_back(out.time, r);
           });
  ASSERT_EQ(reports.size(), 3u);
  EXPECT_EQ(reports[0].second.command_count, 0u) << "while the lift travels, the count before";
  EXPECT_TRUE(reports[0].second.lift.busy);
  EXPECT_TRUE(reports[0].second.lift.up);
  EXPECT_LT(reports[0].first, 0.01);
  EXPECT_EQ(reports[1].second.command_count, 1u);
  EXPECT_FALSE(reports[1].second.lift.ok);
  EXPECT_EQ(reports[1].second.lift.reason, "no pallet here");
  EXPECT_FALSE(reports[1].second.lift.busy);
  EXPECT_NEAR(reports[1].first, sim.params().world.lift_time_s, 0.01);
  EXPECT_EQ(reports[2].second.command_count, 2u) << "held back until command 1 was answered";
  EXPECT_EQ(reports[2].second.lift.reason, "lift busy");
  EXPECT_EQ(reports[2].first, reports[1].first);
  for (const auto& [time, r] : reports)
    EXPECT_EQ(r.vehicle, 0u);
  EXPECT_EQ(sim.liftReport(0).command_count, 2u);
  EXPECT_EQ(sim.liftReport(1).command_count, 0u);
}

TEST(SimulationTest, SensorsAreDueAtTheirRatesOnSimulatedTime)
{
  NodeParams params = twoRooms();
  params.clock_rate_hz = 100.0;
  Simulation sim(params, lanesFor(params));
  const std::size_t vehicles = sim.world().vehicleCount();
  ASSERT_EQ(vehicles, 4u);
  int odometry = 0, fixes = 0, scans = 0, clocks = 0, markers = 0;
  auto count = [&](const Outputs& out)
  {
    if (out.time > 10.0 - 1e-6)  // [0, 10 s)
      return;
    if (!out.odometry.empty())
    {
      ++odometry;
      ASSERT_EQ(out.odometry.size(), vehicles);
      EXPECT_NEAR(std::remainder(out.time, 0.02), 0.0, 1e-6);
      EXPECT_EQ(out.odometry[2].truth.x, sim.world().truePose(2).x);
      EXPECT_EQ(out.odometry[2].odom.x, sim.world().odomPose(2).x);
    }
    if (!out.pose_fixes.empty())
    {
      ++fixes;
      ASSERT_EQ(out.pose_fixes.size(), vehicles);
      EXPECT_NEAR(std::remainder(out.time, 0.5), 0.0, 1e-6);
    }
    scans += out.scans;
    clocks += out.clock;
    markers += out.markers;
  };
  const Outputs first = sim.start();
  EXPECT_EQ(first.time, 0.0);
  EXPECT_EQ(first.pallet_events.size(), 3u) << "a pallet at each loading station from time 0";
  EXPECT_TRUE(first.clock && first.scans && first.markers);
  count(first);
  runUntil(sim, 10.0, count);
  EXPECT_EQ(odometry, 500);  // odom_rate_hz 50
  EXPECT_EQ(fixes, 20);      // pose_fix_rate_hz 2
  EXPECT_EQ(scans, 100);     // laser_rate_hz 10
  EXPECT_EQ(clocks, 1000);
  EXPECT_EQ(markers, 50);

  // Without a clock rate, the clock goes with every step; without the laser, no scans.
  params.clock_rate_hz = 0.0;
  params.world.laser = false;
  Simulation every(params, lanesFor(params));
  clocks = 0;
  scans = 0;
  for (int i = 0; i < 100; ++i)
  {
    const Outputs out = i == 0 ? every.start() : every.step();
    clocks += out.clock;
    scans += out.scans;
  }
  EXPECT_EQ(clocks, 100);
  EXPECT_EQ(scans, 0);
}

/// Every pose fix of `steps` steps (at pose_fix_rate_hz 200: one per step) minus the true pose of its instant.
std::vector<Pose2> fixErrors(const NodeParams& params, int steps)
{
  Simulation sim(params, lanesFor(params));
  std::vector<Pose2> errors;
  for (int i = 0; i < steps; ++i)
  {
    const Outputs out = i == 0 ? sim.start() : sim.step();
    EXPECT_EQ(out.pose_fixes.size(), sim.world().vehicleCount()) << "at " << out.time;
    for (std::size_t v = 0; v < out.pose_fixes.size(); ++v)
    {
      const Pose2 truth = sim.world().truePose(v);
      errors.push_back(
        {out.pose_fixes[v].x - truth.x, out.pose_fixes[v].y - truth.y, out.pose_fixes[v].yaw - truth.yaw});
    }
  }
  return errors;
}

TEST(SimulationTest, PoseFixNoiseIsSeededAndHasTheConfiguredDeviation)
{
  NodeParams params = twoRooms();
  params.world.pose_fix_rate_hz = 200.0;
  params.world.pose_fix_noise_m = 0.05;
  params.world.pose_fix_noise_rad = 0.02;
  params.world.seed = 7;
  const std::vector<Pose2> errors = fixErrors(params, 1000);
  ASSERT_EQ(errors.size(), 4000u);
  double sx = 0.0, sy = 0.0, syaw = 0.0, sxx = 0.0, syy = 0.0, syawyaw = 0.0;
  for (const Pose2& e : errors)
  {
    sx += e.x;
    sy += e.y;
    syaw += e.yaw;
    sxx += e.x * e.x;
    syy += e.y * e.y;
    syawyaw += e.yaw * e.yaw;
  }
  const double n = static_cast<double>(errors.size());
  // 4000 draws: the mean within 4 standard errors of 0, the deviation within 5 % (4.5 standard errors).
  EXPECT_NEAR(sx / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sy / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(syaw / n, 0.0, 4.0 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sxx / n), 0.05, 0.05 * 0.05);
  EXPECT_NEAR(std::sqrt(syy / n), 0.05, 0.05 * 0.05);
  EXPECT_NEAR(std::sqrt(syawyaw / n), 0.02, 0.05 * 0.02);

  // The same seed, the same fixes; another seed, others.
  const std::vector<Pose2> again = fixErrors(params, 50);
  for (std::size_t i = 0; i < again.size(); ++i)
  {
    EXPECT_EQ(again[i].x, errors[i].x);
    EXPECT_EQ(again[i].yaw, errors[i].yaw);
  }
  params.world.seed = 8;
  EXPECT_NE(fixErrors(params, 1)[0].x, errors[0].x);
}

TEST(SimulationTest, TimeWaitsForALaggingControllerUntilTheTimeout)
{
  NodeParams params = twoRooms();
  params.max_control_lag_s = 0.1;
  params.control_wait_timeout_s = 30.0;
  Simulation sim(params, lanesFor(params));
  sim.start();
  const auto stepWhileFree = [&sim](double wall)
  {
    for (int i = 0; i < 1000 && sim.hold(wall) == Simulation::Hold::None; ++i)
      sim.step();
  };
  // A vehicle whose controller has sent no heartbeat yet does not hold time.
  runUntil(sim, 0.5);
  EXPECT_EQ(sim.hold(0.0), Simulation::Hold::None);

  sim.heartbeat(0, 0.5);
  stepWhileFree(1.0);  // the wait begins at wall 1 s
  const double held = sim.time();
  EXPECT_GT(held - 0.5, 0.1);
  EXPECT_LT(held - 0.5, 0.1 + sim.params().world.step_s + 1e-9);
  EXPECT_TRUE(sim.controllerLags());
  EXPECT_EQ(sim.hold(1.0), Simulation::Hold::Wait);
  EXPECT_EQ(sim.hold(30.99), Simulation::Hold::Wait);
  sim.heartbeat(0, 0.2);  // older than the last: changes nothing
  EXPECT_EQ(sim.hold(30.99), Simulation::Hold::Wait);

  // The controller catches up: time goes on, until it lags again.
  sim.heartbeat(0, held);
  EXPECT_EQ(sim.hold(31.0), Simulation::Hold::None);
  stepWhileFree(40.0);  // the next wait begins at wall 40 s
  EXPECT_GT(sim.time(), held + 0.1);
  EXPECT_EQ(sim.hold(40.0), Simulation::Hold::Wait);
  EXPECT_EQ(sim.hold(69.99), Simulation::Hold::Wait);
  // Past control_wait_timeout_s of wall time one step goes (the controller may have died); the next waits again.
  EXPECT_EQ(sim.hold(70.0), Simulation::Hold::Expired);
  const double before = sim.time();
  sim.step();
  EXPECT_GT(sim.time(), before);
  EXPECT_EQ(sim.hold(70.0), Simulation::Hold::Wait);
  EXPECT_EQ(sim.hold(100.0), Simulation::Hold::Expired);

  // With max_control_lag_s 0 the rule is off.
  params.max_control_lag_s = 0.0;
  Simulation off(params, lanesFor(params));
  off.heartbeat(0, 0.0);
  runUntil(off, 1.0);
  EXPECT_FALSE(off.controllerLags());
  EXPECT_EQ(off.hold(0.0), Simulation::Hold::None);
}

TEST(SimulationTest, PacingKeepsTheRealTimeFactorAndTheRunEndsAtMaxTime)
{
  NodeParams params = twoRooms();
  params.world.real_time_factor = 2.0;
  params.max_time_s = 0.5;
  Simulation sim(params, lanesFor(params));
  sim.start();
  runUntil(sim, 0.45);
  EXPECT_FALSE(sim.finished());
  EXPECT_NEAR(sim.pacingDelay(0.1), 0.45 / 2.0 - 0.1, 1e-9);
  EXPECT_EQ(sim.pacingDelay(1.0), 0.0) << "behind: no wait";
  runUntil(sim, 0.5);
  EXPECT_TRUE(sim.finished());
  params.world.real_time_factor = 0.0;
  EXPECT_EQ(Simulation(params, lanesFor(params)).pacingDelay(-5.0), 0.0) << "as fast as possible";
}

TEST(SimulationTest, InvalidParametersAreRejected)
{
  const map_processing::LaneGraph lanes = lanesFor(twoRooms());
  NodeParams params = twoRooms();
  params.control_wait_timeout_s = 0.0;
  EXPECT_THROW(Simulation(params, lanes), std::invalid_argument);
  params = twoRooms();
  params.graph_wait_s = 0.0;
  EXPECT_THROW(Simulation(params, lanes), std::invalid_argument);
  params = NodeParams();
  EXPECT_THROW(Simulation(params, lanes), std::invalid_argument) << "no map";
}

// The world and the scheduler must mean the same vehicle: a graph built for another footprint is refused, naming
// both sides' parameters.
TEST(SimulationTest, AGraphBuiltForAnotherFootprintIsRefused)
{
  NodeParams bare = twoRooms();
  bare.world.pallet_length_m = bare.world.pallet_width_m = 0.0;
  try
  {
    Simulation sim(twoRooms(), lanesFor(bare));
    FAIL() << "a graph for the bare vehicle was taken by a world of EUR pallets";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("0.000 x 0.000 m load (map_processing's vehicle_length ... load_width)"),
              std::string::npos)
      << e.what();
    EXPECT_NE(std::string(e.what()).find("1.200 x 0.800 m pallets (chassis_length_m ... pallet_width_m)"),
              std::string::npos)
      << e.what();
  }
  EXPECT_EQ(footprintMismatch(lanesFor(twoRooms()).footprint(), twoRooms().world), "");
}

}  // namespace
}  // namespace ode_simulator
