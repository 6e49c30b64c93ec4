// Whole runs in one process: the real planner and scheduler on the simulated fleet. Every
// scenario, supervisor, planner and release policy must finish with every pallet delivered in
// loading order and nothing the monitor objects to.
#include <gtest/gtest.h>

#include "batch_fixtures.h"

#ifndef WAREHOUSIM_ORDERS
#define WAREHOUSIM_ORDERS "orders"
#endif

namespace warehousim
{
namespace
{
mission_planner::MissionPlan scenario(const std::string& name)
{
  return mission_planner::makeMissions(mission_planner::readScenario(std::string(WAREHOUSIM_ORDERS) + "/" + name));
}

/// Every mission finished and nothing the monitor objects to.
void expectNoIncident(const RunResult& result)
{
  EXPECT_TRUE(result.complete);
  expectNothingAmiss(result);
}

void expectClean(const RunResult& result, std::size_t pallets)
{
  expectNoIncident(result);
  EXPECT_EQ(result.metrics.pallets, static_cast<int>(pallets));
  EXPECT_GE(result.metrics.time_s, result.metrics.lb_s);
}

TEST(BatchRunTest, TableTwoScenariosWithBothSupervisors)
{
  for (const char* name : {"s1", "s2", "s3"})
    for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
    {
      SCOPED_TRACE(std::string(name) + " " + supervisor);
      RunConfig config;
      selectSupervisor(config, supervisor);
      const mission_planner::MissionPlan plan = scenario(name);
      const RunResult result = runBatch(vmac2011(), plan, config);
      expectClean(result, plan.missions.size());
      EXPECT_EQ(result.metrics.loading.size(), 2u);
    }
}

TEST(BatchRunTest, EveryPlannerAndReleasePolicy)
{
  for (const char* method : {"munkres", "munkres_sa", "cyclic", "max_demand", "greedy"})
    for (const char* release : {"on_group_done", "on_pickup"})
    {
      SCOPED_TRACE(std::string(method) + " " + release);
      RunConfig config;
      config.planner.method = method;
      config.planner.release = release;
      const mission_planner::MissionPlan plan = scenario("s3");
      expectClean(runBatch(vmac2011(), plan, config), plan.missions.size());
    }
}

TEST(BatchRunTest, FewerVehiclesStillFinish)
{
  for (std::size_t vehicles : {1u, 2u, 3u})
  {
    RunConfig config;
    config.vehicles = vehicles;
    const mission_planner::MissionPlan plan = scenario("s2");
    expectClean(runBatch(vmac2011(), plan, config), plan.missions.size());
  }
}

TEST(BatchRunTest, DeterministicForASeed)
{
  RunConfig config;
  config.sim.seed = 7;
  const mission_planner::MissionPlan plan = scenario("s1");
  const RunResult a = runBatch(vmac2011(), plan, config);
  const RunResult b = runBatch(vmac2011(), plan, config);
  EXPECT_EQ(a.metrics.time_s, b.metrics.time_s);
  EXPECT_EQ(a.metrics.distance_m, b.metrics.distance_m);
  EXPECT_EQ(a.metrics.loading, b.metrics.loading);
}

TEST(BatchRunTest, TheControlLoopsCostsAreSplitIntoAssignmentPlanningAndGranting)
{
  RunConfig config;
  selectSupervisor(config, "tpg");
  const mission_planner::MissionPlan plan = scenario("s1");
  const RunResult result = runBatch(vmac2011(), plan, config);
  expectClean(result, plan.missions.size());
  EXPECT_FALSE(result.assignment_s.empty());
  EXPECT_FALSE(result.planning_s.empty());
  ASSERT_EQ(result.grant_s.size(), result.scheduling_s.size());
  double planning = 0.0, scheduling = 0.0;
  for (std::size_t k = 0; k < result.grant_s.size(); ++k)
  {
    EXPECT_GE(result.grant_s[k], 0.0);
    EXPECT_LE(result.grant_s[k], result.scheduling_s[k]);
    scheduling += result.scheduling_s[k];
  }
  for (double s : result.planning_s)
    planning += s;
  EXPECT_LE(planning, scheduling + 1e-9);  // all planning happens inside the scheduler's handling of events
}

TEST(BatchRunTest, ASlowVehicleAndOneThatStopsAWhileWithEverySupervisor)
{
  // Faults of execution, not of planning: agv_2 drives at 40 % of its speed throughout, agv_3 stands still for
  // 100 s in the middle of the run. Every supervisor must wait for them, never run into them or lock up.
  for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
  {
    SCOPED_TRACE(supervisor);
    RunConfig config;
    selectSupervisor(config, supervisor);
    const mission_planner::MissionPlan plan = scenario("s2");
    const RunResult clean = runBatch(vmac2011(), plan, config);
    config.sim.faults = "agv_2:slow=0.4,agv_3:pause=150+100";
    const RunResult faulty = runBatch(vmac2011(), plan, config);
    expectClean(faulty, plan.missions.size());
    EXPECT_NE(faulty.metrics.time_s, clean.metrics.time_s);  // the faults took effect
  }
}

TEST(BatchRunTest, ALinkCutForAWhileWithEverySupervisor)
{
  // agv_1's link is down from 100 to 160 s, agv_4's from 300 to 330 s: the scheduler sees them offline (static
  // obstacles where they hold resources), they finish what they were sent, their reports arrive when the link is
  // back. Nothing is lost, nobody collides, the fleet does not lock up (lookahead did, before its finishability
  // after a fault used its own search).
  for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
  {
    SCOPED_TRACE(supervisor);
    RunConfig config;
    selectSupervisor(config, supervisor);
    config.sim.faults = "agv_1:offline=100+60,agv_4:offline=300+30";
    const mission_planner::MissionPlan plan = scenario("s1");
    const RunResult cut = runBatch(vmac2011(), plan, config);
    expectClean(cut, plan.missions.size());
    config.sim.faults.clear();
    EXPECT_NE(cut.metrics.time_s, runBatch(vmac2011(), plan, config).metrics.time_s);  // the cuts took effect
  }
}

/// After breakdowns: every pallet delivered or reported with a reason, nothing the monitor objects to.
void expectAccounted(const RunResult& result, std::size_t pallets)
{
  expectNoIncident(result);
  EXPECT_EQ(result.metrics.pallets + static_cast<int>(result.undeliverable.size()), static_cast<int>(pallets));
  for (const std::string& line : result.undeliverable)
    EXPECT_NE(line.find("): "), std::string::npos) << line;  // with its reason
}

TEST(BatchRunTest, AVehicleThatBreaksDownForGoodWithEverySupervisor)
{
  const mission_planner::MissionPlan plan = scenario("s1");
  for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
  {
    SCOPED_TRACE(supervisor);
    RunConfig config;
    selectSupervisor(config, supervisor);
    // agv_2 stops for good at 50 s out of the others' way: they deliver everything round it.
    config.sim.faults = "agv_2:break=50";
    expectClean(runBatch(vmac2011(), plan, config), plan.missions.size());
    // On one-way lanes and single spurs a breakdown can cut stations off: what cannot be reached is reported, the rest
    // delivered; vehicles trapped behind it are retired too.
    for (const char* fault : {"agv_1:break=100", "agv_3:break=200", "agv_4:break=300", "agv_1:break=400"})
    {
      SCOPED_TRACE(fault);
      config.sim.faults = fault;
      expectAccounted(runBatch(vmac2011(), plan, config), plan.missions.size());
    }
  }
  // agv_1 breaks down at 100 s with the pallet of mission 10 on board: it is reported stranded there, and the
  // mission is done again or reported.
  RunConfig config;
  selectSupervisor(config, "banker");
  config.sim.faults = "agv_1:break=100";
  const RunResult stranded = runBatch(vmac2011(), plan, config);
  expectAccounted(stranded, plan.missions.size());
  ASSERT_EQ(stranded.stranded.size(), 1u);
  EXPECT_NE(stranded.stranded[0].find("stranded on agv_1 broke down"), std::string::npos) << stranded.stranded[0];
}

TEST(BatchRunTest, AVehicleSilentPastTheBreakdownTimeoutIsRetired)
{
  // agv_2's link is down from 50 to 400 s: after breakdown_timeout_s (120 s) it is taken as broken down, its
  // missions go to the others; when the link comes back it is not given work again.
  const mission_planner::MissionPlan plan = scenario("s2");
  RunConfig config;
  config.sim.faults = "agv_2:offline=50+350";
  const RunResult result = runBatch(vmac2011(), plan, config);
  expectAccounted(result, plan.missions.size());
  EXPECT_GT(result.metrics.pallets, 0);
  // agv_2 is retired; a vehicle that was behind it on a one-way lane when it stopped is trapped and retired too.
  ASSERT_GE(result.broken.size(), 1u);
  int offline = 0;
  for (const std::string& broken : result.broken)
  {
    const bool silent = broken.rfind("agv_2: offline since t=", 0) == 0;
    offline += silent ? 1 : 0;
    EXPECT_TRUE(silent || broken.find("stuck behind agv_2") != std::string::npos) << broken;
  }
  EXPECT_EQ(offline, 1);
  // Back within the timeout, it is waited for and goes on working.
  config.sim.faults = "agv_2:offline=50+100";
  const RunResult back = runBatch(vmac2011(), plan, config);
  expectClean(back, plan.missions.size());
  EXPECT_TRUE(back.broken.empty());
}

TEST(BatchRunTest, BridgesThatDieAndComeBackWithEverySupervisor)
{
  // agv_2's bridge is down from 100 to 120 s, agv_4's from 250 to 270 s: each stops and forgets what it had not
  // finished; back with a new session, it is sent what was under way again and joins it where it stands.
  const mission_planner::MissionPlan plan = scenario("s2");
  for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
  {
    SCOPED_TRACE(supervisor);
    RunConfig config;
    selectSupervisor(config, supervisor);
    config.sim.faults = "agv_2:restart=100+20,agv_4:restart=250+20";
    const RunResult restarted = runBatch(vmac2011(), plan, config);
    expectClean(restarted, plan.missions.size());
    EXPECT_TRUE(restarted.broken.empty());
    config.sim.faults.clear();
    // They took effect: on someone's times (the makespan alone can come out the same).
    EXPECT_NE(restarted.vehicles, runBatch(vmac2011(), plan, config).vehicles);
    // Commands sent while its bridge is down are lost, and sent again with the rest: the world received them
    // at once and then again, and agv_3 drove a path twice, the second time backwards into agv_1 (the sweep).
    config.sim.faults = "agv_3:restart=300+60";
    expectClean(runBatch(vmac2011(), scenario("s1"), config), plan.missions.size());
  }
}

TEST(BatchRunTest, LargeMapWithManyTrucks)
{
  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(WAREHOUSIM_MAPS) + "/large.mif"), map_processing::GraphParams());
  std::vector<mission_planner::TruckOrder> orders;
  const char* types = "ABCDEFGHIJKL";
  for (int t = 1; t <= 4; ++t)
    orders.push_back(mission_planner::parseTruckOrder(
      "<truckOrder truck=\"Truck-" + std::to_string(t) + "\"><stop id=\"1\"><pallet type=\"" +
        std::string(1, types[t]) + "\" quantity=\"2\"/></stop><stop id=\"2\"><pallet type=\"" +
        std::string(1, types[t + 6]) + "\" quantity=\"1\"/></stop></truckOrder>",
      "t" + std::to_string(t) + ".xml"));
  const mission_planner::MissionPlan plan = mission_planner::makeMissions(orders);
  RunConfig config;
  config.vehicles = 8;
  expectClean(runBatch(graph, plan, config), plan.missions.size());
}

TEST(BatchRunTest, TwoHundredVehiclesOnTheXlMap)
{
  // maps/xl with 200 vehicles and a lifelong stream for fifteen minutes: everyone leaves a dock of its own, pallets
  // are delivered (the first after about nine minutes: the docks are far from the work), nothing collides or locks.
  // (Its costs as the fleet grows are make bench-scale's.)
  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(WAREHOUSIM_MAPS) + "/xl.mif"), map_processing::GraphParams());
  RunConfig config;
  selectSupervisor(config, "tpg");
  config.vehicles = 200;
  mission_planner::StreamParams stream;
  stream.pallets_per_hour = 1200.0;
  stream.duration_s = 900.0;
  config.arrivals = mission_planner::generateStream(graph, stream);
  config.duration_s = stream.duration_s;
  config.warmup_s = 100.0;
  const RunResult result = runBatch(graph, mission_planner::MissionPlan(), config);
  expectNothingAmiss(result);
  EXPECT_GT(result.metrics.pallets, 0);
  EXPECT_GT(result.metrics.distance_m, 0.0);
}

}  // namespace
}  // namespace warehousim
