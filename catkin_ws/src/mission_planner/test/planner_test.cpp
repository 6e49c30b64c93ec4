#include <gtest/gtest.h>

#include <set>

#include "mission_planner/mission_planner.h"
#include "test_maps.h"

namespace mission_planner
{
namespace
{
using map_processing::NodeId;

struct Outcome
{
  std::map<std::string, std::vector<MissionId>> loaded;  ///< per truck, in delivery order
  int rounds = 0;
  int idle_vehicle_rounds = 0;  ///< vehicles left without a mission after a round's dispatch
};

/// A minimal fleet: each round, every vehicle with a mission picks (if not yet) and delivers
/// when the truck may take it; idle vehicles are dispatched. Checks the loading order as it goes.
/// The vehicles (named after their docks) in out_of_service are taken out of service at the start.
Outcome runFleet(const std::string& scenario, PlannerParams params, const std::set<std::string>& out_of_service)
{
  const auto& graph = vmac2011();
  MissionPlanner planner(graph, scenarioPlan(scenario), params);
  std::map<std::string, NodeId> dock;
  for (NodeId d : graph.stations(map_processing::NodeKind::Dock))
  {
    dock[graph.node(d).name] = d;
    planner.updateVehicle({graph.node(d).name, d, 0.0, true});
  }
  for (const std::string& vehicle : out_of_service)
    EXPECT_EQ(planner.setInService(vehicle, false), "");
  std::map<std::string, Dispatch> carrying;
  Outcome outcome;
  while (!planner.book().complete() && outcome.rounds < 1000)
  {
    ++outcome.rounds;
    for (const Dispatch& d : planner.dispatch())
    {
      EXPECT_FALSE(carrying.count(d.vehicle)) << d.vehicle << " got two missions";
      EXPECT_FALSE(out_of_service.count(d.vehicle)) << d.vehicle << " is out of service";
      carrying[d.vehicle] = d;
      planner.picked(d.mission);
    }
    outcome.idle_vehicle_rounds += static_cast<int>(dock.size() - carrying.size());
    for (auto it = carrying.begin(); it != carrying.end();)
    {
      // With part of the fleet out of service, Dock-2 is slow (delivers every fourth round): more interleavings.
      const bool slow = !out_of_service.empty() && it->first == "Dock-2" && outcome.rounds % 4 != 0;
      if (slow || !planner.book().mayDeliver(it->second.mission))
      {
        ++it;
        continue;
      }
      planner.delivered(it->second.mission);
      outcome.loaded[planner.book().plan().missions[it->second.mission].truck].push_back(it->second.mission);
      planner.updateVehicle({it->first, it->second.output, 0.0, true});
      it = carrying.erase(it);
    }
  }
  EXPECT_TRUE(planner.book().complete());
  EXPECT_EQ(planner.book().count(MissionState::Delivered), planner.book().plan().missions.size());
  return outcome;
}

Outcome runToCompletion(const std::string& scenario, PlannerParams params)
{
  return runFleet(scenario, params, {});
}

/// Delivered groups never go backwards: the loading order of each truck holds.
void expectLoadingOrder(const Outcome& outcome, const MissionPlan& plan)
{
  for (const auto& [truck, missions] : outcome.loaded)
  {
    int group = 0;
    for (MissionId id : missions)
    {
      EXPECT_GE(plan.missions[id].group, group) << truck;
      group = plan.missions[id].group;
    }
    EXPECT_EQ(missions.size(),
              [&]
              {
                std::size_t n = 0;
                for (const Mission& m : plan.missions)
                  n += m.truck == truck;
                return n;
              }());
  }
}

/// Runs run(scenario, params) for S1-S3 with every method and release policy, and checks the loading order.
void expectOrderWithEveryMethod(Outcome (*run)(const std::string&, PlannerParams))
{
  for (const char* scenario : {"s1", "s2", "s3"})
    for (const char* method : {"munkres", "munkres_sa", "cyclic", "max_demand", "greedy"})
      for (const char* release : {"on_group_done", "on_pickup"})
      {
        SCOPED_TRACE(std::string(scenario) + " " + method + " " + release);
        PlannerParams params;
        params.method = method;
        params.release = release;
        expectLoadingOrder(run(scenario, params), scenarioPlan(scenario));
      }
}

TEST(MissionPlannerTest, EveryMethodAndPolicyDeliversEverythingInOrder)
{
  expectOrderWithEveryMethod(runToCompletion);
}

TEST(MissionPlannerTest, OnPickupFetchesTheNextGroupOnceTheEarlierArePicked)
{
  // One truck loading [A] [A] [A], three idle vehicles. A group may be fetched once every pallet before it is on a
  // vehicle, never further ahead: a pallet of a later group waits on its vehicle until the truck may take it, and
  // taken at the start (as every later group once could be) it kept two of four vehicles out of the work for most
  // of S3.
  const auto& graph = vmac2011();
  MissionPlan plan;
  plan.missions = {{0, "A", "Truck-1", 3, 0}, {1, "A", "Truck-1", 2, 1}, {2, "A", "Truck-1", 1, 2}};
  plan.groups["Truck-1"] = {{3, {0}}, {2, {1}}, {1, {2}}};
  PlannerParams params;
  params.release = "on_pickup";
  MissionPlanner planner(graph, plan, params);
  for (const char* dock : {"Dock-1", "Dock-2", "Dock-3"})
    planner.updateVehicle({std::string("agv_") + dock[5], graph.findStation(dock), 0.0, true});
  const auto missions = [](const std::vector<Dispatch>& dispatched)
  {
    std::vector<MissionId> ids;
    for (const Dispatch& d : dispatched)
      ids.push_back(d.mission);
    return ids;
  };
  EXPECT_EQ(missions(planner.dispatch()), std::vector<MissionId>{0});
  EXPECT_TRUE(planner.dispatch().empty()) << "the second group is fetched only once the first is picked";
  planner.picked(0);
  EXPECT_EQ(missions(planner.dispatch()), std::vector<MissionId>{1});
  EXPECT_TRUE(planner.dispatch().empty());
  planner.picked(1);
  EXPECT_EQ(missions(planner.dispatch()), std::vector<MissionId>{2});
  EXPECT_FALSE(planner.book().mayDeliver(2));
}

/// With dispatch_busy: a vehicle carrying a pallet is busy and may be given its next mission, which it starts
/// once it has delivered. The fleet must still finish: a vehicle holding a pallet of a later stop waits at the
/// truck, so the earlier pallets must go to others.
Outcome runWithNextMissions(const std::string& scenario, PlannerParams params)
{
  const auto& graph = vmac2011();
  params.dispatch_busy = true;
  MissionPlanner planner(graph, scenarioPlan(scenario), params);
  std::vector<std::string> fleet;
  for (NodeId d : graph.stations(map_processing::NodeKind::Dock))
  {
    fleet.push_back(graph.node(d).name);
    planner.updateVehicle({graph.node(d).name, d, 0.0, true});
  }
  std::map<std::string, Dispatch> carrying, next;
  Outcome outcome;
  while (!planner.book().complete() && outcome.rounds < 1000)
  {
    ++outcome.rounds;
    for (const Dispatch& d : planner.dispatch())
    {
      if (carrying.count(d.vehicle))
      {
        EXPECT_FALSE(next.count(d.vehicle)) << d.vehicle << " got two next missions";
        // Its pallet must be deliverable now: else it waits, maybe for the very mission it was given next.
        EXPECT_TRUE(planner.book().mayDeliver(carrying[d.vehicle].mission))
          << d.vehicle << " carries mission " << carrying[d.vehicle].mission << " (not yet deliverable) and got "
          << d.mission << " next";
        next[d.vehicle] = d;
        continue;
      }
      carrying[d.vehicle] = d;
      planner.picked(d.mission);
    }
    for (const std::string& v : fleet)
    {
      const auto it = carrying.find(v);
      if (it == carrying.end())
        continue;
      // Every other round only, so that vehicles carry pallets of later stops while others are still pending.
      if (planner.book().mayDeliver(it->second.mission) && outcome.rounds % 2 == 0)
      {
        planner.delivered(it->second.mission);
        outcome.loaded[planner.book().plan().missions[it->second.mission].truck].push_back(it->second.mission);
        const NodeId at = it->second.output;
        carrying.erase(it);
        const auto n = next.find(v);
        if (n != next.end())
        {
          carrying[v] = n->second;
          planner.picked(n->second.mission);
          next.erase(n);
        }
        else
        {
          planner.updateVehicle({v, at, 0.0, true});
          continue;
        }
      }
      VehicleStatus busy{v, carrying[v].output, 10.0, false};
      busy.takes_next = !next.count(v);
      planner.updateVehicle(busy);
    }
  }
  EXPECT_TRUE(planner.book().complete()) << "stalled after " << outcome.rounds << " rounds";
  return outcome;
}

TEST(MissionPlannerTest, NextMissionsForBusyVehiclesNeverStallTheOrder)
{
  // A vehicle fetching early (on_pickup) may hold a pallet that has to wait for earlier ones; given one of those
  // as its next mission, nobody would bring it (S3, munkres_sa: every vehicle ended parked).
  expectOrderWithEveryMethod(runWithNextMissions);
}

TEST(MissionPlannerTest, OnlyIdleVehiclesAreDispatched)
{
  const auto& graph = vmac2011();
  MissionPlanner planner(graph, scenarioPlan("s1"), PlannerParams());
  const NodeId dock = graph.findStation("Dock-1");
  planner.updateVehicle({"agv_1", dock, 0.0, true});
  planner.updateVehicle({"agv_2", graph.findStation("Dock-2"), 30.0, false});
  const std::vector<Dispatch> first = planner.dispatch();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].vehicle, "agv_1");
  EXPECT_GT(first[0].cost, 0.0);
  EXPECT_TRUE(planner.dispatch().empty());  // agv_1 is busy now until it reports
  planner.returned(first[0].mission);
  planner.updateVehicle({"agv_1", dock, 0.0, true});
  EXPECT_EQ(planner.dispatch().size(), 1u);
}

TEST(MissionPlannerTest, AVehicleOutOfServiceFinishesWhatItHoldsAndGetsNothingNew)
{
  const auto& graph = vmac2011();
  MissionPlanner planner(graph, scenarioPlan("s1"), PlannerParams());
  planner.updateVehicle({"agv_1", graph.findStation("Dock-1"), 0.0, true});
  planner.updateVehicle({"agv_2", graph.findStation("Dock-2"), 0.0, true});
  EXPECT_NE(planner.setInService("agv_9", false).find("agv_9"), std::string::npos);
  EXPECT_EQ(planner.setInService("agv_2", false), "");
  EXPECT_EQ(planner.outOfService(), std::set<std::string>{"agv_2"});
  const std::vector<Dispatch> first = planner.dispatch();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].vehicle, "agv_1");
  // Out of service while busy: it finishes its mission, then stays idle.
  EXPECT_EQ(planner.setInService("agv_1", false), "");
  planner.picked(first[0].mission);
  planner.delivered(first[0].mission);
  planner.updateVehicle({"agv_1", first[0].output, 0.0, true});
  EXPECT_TRUE(planner.dispatch().empty());
  EXPECT_EQ(planner.book().count(MissionState::Undeliverable), 0u);  // the missions wait: nothing is reported lost
  EXPECT_EQ(planner.setInService("agv_2", true), "");
  const std::vector<Dispatch> back = planner.dispatch();
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].vehicle, "agv_2");
}

/// The vehicles in service carry everything, in loading order, one of them slow.
TEST(MissionPlannerTest, WithHalfTheFleetOutOfServiceEveryPalletStillComesInOrder)
{
  expectOrderWithEveryMethod(
    [](const std::string& scenario, PlannerParams params) {
      return runFleet(scenario, params, {"Dock-3", "Dock-4"});
    });
  expectOrderWithEveryMethod(
    [](const std::string& scenario, PlannerParams params) {
      return runFleet(scenario, params, {"Dock-2", "Dock-3", "Dock-4"});
    });
}

TEST(MissionPlannerTest, WeighedInTimeABusyVehicleCountsWhatItStillDrives)
{
  // Two pallets of A for Truck-1. agv_2 takes the first at its dock; then agv_1 comes online at its own. Counted as
  // if agv_2 stood at the truck already (0 m still to drive), agv_2 was the better vehicle for the second pallet,
  // so nobody was dispatched and agv_1 stayed idle (S2 seed 1: agv_4 idle at Truck-1 from 239 to 292 s with two
  // missions pending). It still has to drive to Loading-A and then the truck: agv_1 is the one.
  const auto& graph = vmac2011();
  MissionPlan plan;
  plan.missions = {{0, "A", "Truck-1", 1, 0}, {1, "A", "Truck-1", 1, 0}};
  plan.groups["Truck-1"] = {{1, {0, 1}}};
  PlannerParams params;
  params.method = "munkres";
  params.cost = "time";
  MissionPlanner planner(graph, plan, params);
  planner.updateVehicle({"agv_2", graph.findStation("Dock-2"), 0.0, true});
  ASSERT_EQ(planner.dispatch().size(), 1u);
  planner.updateVehicle({"agv_2", graph.findStation("Dock-2"), 0.0, false});
  planner.updateVehicle({"agv_1", graph.findStation("Dock-1"), 0.0, true});
  const std::vector<Dispatch> next = planner.dispatch();
  ASSERT_EQ(next.size(), 1u) << "the idle vehicle is left without the mission";
  EXPECT_EQ(next[0].vehicle, "agv_1");
}

TEST(MissionPlannerTest, TheLastPalletGoesToTheVehicleThatBringsItSoonestNotToTheNearestSlowOne)
{
  // One pallet of A for Truck-1, agv_1 at Dock-3 and agv_2 at Dock-1; agv_1, a little nearer, gets it at first
  // (vmac2011: the docks are almost as far from the work). Once agv_1 has been driving at half the fleet's speed, agv_2
  // does.
  const auto& graph = vmac2011();
  MissionPlan plan;
  plan.missions = {{0, "A", "Truck-1", 1, 0}};
  plan.groups["Truck-1"] = {{1, {0}}};
  for (const double agv_1_moving_s : {200.0, 400.0})
  {
    MissionPlanner planner(graph, plan, PlannerParams());
    VehicleStatus agv_1{"agv_1", graph.findStation("Dock-3"), 0.0, true};
    VehicleStatus agv_2{"agv_2", graph.findStation("Dock-1"), 0.0, true};
    agv_1.driven_m = agv_2.driven_m = 100.0;
    agv_1.moving_s = agv_1_moving_s;
    agv_2.moving_s = 200.0;
    const double to_1 = AssignmentProblem(graph, plan, {agv_1}, {0}).costs()(0, 0);
    const double to_2 = AssignmentProblem(graph, plan, {agv_2}, {0}).costs()(0, 0);
    ASSERT_LT(to_1, to_2);
    ASSERT_LT(to_2, 2.0 * to_1);
    planner.updateVehicle(agv_1);
    planner.updateVehicle(agv_2);
    const std::vector<Dispatch> dispatched = planner.dispatch();
    ASSERT_EQ(dispatched.size(), 1u);
    EXPECT_EQ(dispatched[0].vehicle, agv_1_moving_s > 200.0 ? "agv_2" : "agv_1");
  }
}

TEST(MissionPlannerTest, UnreachableMissionsAreReportedNotLost)
{
  // A graph whose only loading station is cut off from the truck.
  map_processing::LaneGraph graph;
  const NodeId dock = graph.addNode({0, 0}, map_processing::NodeKind::Dock, "Dock-1");
  const NodeId truck = graph.addNode({5, 0}, map_processing::NodeKind::Unloading, "Truck-1");
  graph.addNode({50, 50}, map_processing::NodeKind::Loading, "Loading-A", "A");
  graph.addArc(dock, truck, {}, 1, false);
  const MissionPlan plan = makeMissions({parseTruckOrder(
    "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"2\"/></stop></truckOrder>", "o.xml")});
  MissionPlanner planner(graph, plan, PlannerParams());
  planner.updateVehicle({"agv_1", dock, 0.0, true});
  EXPECT_TRUE(planner.dispatch().empty());
  EXPECT_TRUE(planner.book().complete());
  EXPECT_EQ(planner.book().count(MissionState::Undeliverable), 2u);
  EXPECT_NE(planner.book().reason(0).find("Truck-1"), std::string::npos);
}

TEST(MissionPlannerTest, BrokenDownVehiclesLeaveAndWhatTheyBlockIsPlannedRound)
{
  // Dock-1 - junction - Truck-1, with Loading-A on one side of the junction and Loading-A2 (also type A) on the
  // other: a vehicle broken down on the way to Loading-A leaves Loading-A2.
  map_processing::LaneGraph graph;
  const NodeId dock = graph.addNode({0, 0}, map_processing::NodeKind::Dock, "Dock-1");
  const NodeId junction = graph.addNode({5, 0});
  const NodeId truck = graph.addNode({10, 0}, map_processing::NodeKind::Unloading, "Truck-1");
  const NodeId near = graph.addNode({5, 3}, map_processing::NodeKind::Loading, "Loading-A", "A");
  const NodeId far = graph.addNode({5, -8}, map_processing::NodeKind::Loading, "Loading-A2", "A");
  graph.addArc(dock, junction, {}, 1, false);
  graph.addArc(junction, truck, {}, 1, false);
  const map_processing::ArcId to_near = graph.addArc(junction, near, {}, 1, false);
  graph.addArc(junction, far, {}, 1, false);
  const MissionPlan plan = makeMissions({parseTruckOrder(
    "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"2\"/></stop></truckOrder>", "o.xml")});
  MissionPlanner planner(graph, plan, PlannerParams());
  planner.updateVehicle({"agv_1", dock, 0.0, true});
  planner.updateVehicle({"agv_2", dock, 0.0, true});
  std::vector<Dispatch> first = planner.dispatch();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].input, near);
  // agv_1 picked and broke down on the spur to Loading-A: its pallet is stranded, the mission done again; agv_2's
  // mission came back (it could not pass). Both go to agv_2, from Loading-A2.
  const std::string broken = first[0].vehicle == "agv_1" ? "agv_1" : "agv_2";
  const std::string other = broken == "agv_1" ? "agv_2" : "agv_1";
  const MissionId stranded = first[0].vehicle == broken ? first[0].mission : first[1].mission;
  const MissionId returned = first[0].vehicle == broken ? first[1].mission : first[0].mission;
  planner.picked(stranded);
  planner.stranded(stranded, "on " + broken + " near Loading-A");
  planner.returned(returned);
  planner.removeVehicle(broken);
  planner.setBlocked({near}, {to_near});
  planner.updateVehicle({other, dock, 0.0, true});
  const std::vector<Dispatch> again = planner.dispatch();
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].vehicle, other);
  EXPECT_EQ(again[0].input, far);
  // Then Loading-A2 is blocked as well: the last mission is reported, with the reason.
  planner.picked(again[0].mission);
  planner.delivered(again[0].mission);
  planner.updateVehicle({other, truck, 0.0, true});
  planner.setBlocked({near, far}, {to_near});
  EXPECT_TRUE(planner.dispatch().empty());
  EXPECT_TRUE(planner.book().complete());
  EXPECT_EQ(planner.book().count(MissionState::Undeliverable), 1u);
  EXPECT_EQ(planner.book().count(MissionState::Delivered), 1u);
  const MissionId left = again[0].mission == stranded ? returned : stranded;
  EXPECT_NE(planner.book().reason(left).find("round the vehicles broken down"), std::string::npos);
  EXPECT_EQ(planner.book().stranded().size(), 1u);
}

TEST(MissionPlannerTest, WhenEveryVehicleHasBrokenDownEverythingLeftIsReported)
{
  const auto& graph = vmac2011();
  MissionPlanner planner(graph, scenarioPlan("s2"), PlannerParams());
  const NodeId dock = graph.stations(map_processing::NodeKind::Dock).front();
  planner.updateVehicle({"agv_1", dock, 0.0, true});
  const std::vector<Dispatch> dispatched = planner.dispatch();
  ASSERT_EQ(dispatched.size(), 1u);
  planner.returned(dispatched[0].mission);
  planner.removeVehicle("agv_1");
  EXPECT_TRUE(planner.dispatch().empty());
  EXPECT_TRUE(planner.book().complete());  // every group, the later ones included
  EXPECT_EQ(planner.book().count(MissionState::Undeliverable), planner.book().plan().missions.size());
  EXPECT_EQ(planner.book().reason(0), "every vehicle has broken down");
}

}  // namespace
}  // namespace mission_planner
