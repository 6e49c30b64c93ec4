// warehouse_model's lb_tight_s for warehousim's vehicles: hand-computed on a small hub, and never above the time of a
// run (random orders, fleets and supervisors on the VMAC 2011 map and the hub).
#include <warehouse_model/lower_bound.h>

#include <gtest/gtest.h>
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <cmath>
#include <random>
#include <string>

#include "warehousim/batch_run.h"

#ifndef WAREHOUSIM_MAPS
#define WAREHOUSIM_MAPS "/work/main/maps"
#endif

namespace warehousim
{
namespace
{
using map_processing::NodeKind;

/// A hub J with four arms of 10 m: Dock-1 west, Dock-2 south, Loading-A east, Truck-1 north.
map_processing::LaneGraph hub()
{
  map_processing::LaneGraph graph;
  const auto j = graph.addNode({0, 0});
  const auto d1 = graph.addNode({-10, 0}, NodeKind::Dock, "Dock-1");
  const auto d2 = graph.addNode({0, -10}, NodeKind::Dock, "Dock-2");
  const auto a = graph.addNode({10, 0}, NodeKind::Loading, "Loading-A", "A");
  const auto t = graph.addNode({0, 10}, NodeKind::Unloading, "Truck-1");
  for (const auto end : {d1, d2, a, t})
    graph.addArc(j, end, {}, 4, false);
  return graph;
}

mission_planner::MissionPlan order(const std::string& truck, const std::string& pallets)
{
  return mission_planner::makeMissions({mission_planner::parseTruckOrder(
    "<truckOrder truck=\"" + truck + "\"><stop id=\"1\">" + pallets + "</stop></truckOrder>", "t.xml")});
}

TEST(LowerBoundTest, HubPartsByHand)
{
  const map_processing::LaneGraph graph = hub();
  const mission_planner::MissionPlan plan = order("Truck-1", "<pallet type=\"A\" quantity=\"4\"/>");
  SimParams params;  // 0.5 m/s, 1 rad/s, 2 s lifts, 5 s production
  const double turn = M_PI;
  const warehouse_model::TightBound bound = warehouse_model::tightTimeLowerBound(graph, plan, params.timing(), 2);
  // (a) two missions from the docks (40 s to A, lift, turn round, 40 s to the truck, lower), two from the truck
  // (turn round there first): over two vehicles.
  const double from_dock = 40 + 2 + turn + 40 + 2, from_truck = turn + from_dock;
  EXPECT_NEAR(bound.work_s, (2 * from_dock + 2 * from_truck) / 2, 1e-9);
  // (b) A's spur, one vehicle at a time: reached at 20 s, four visits of 20 s in, lift, turn, 20 s out, then
  // 20 s on to the truck and the drop.
  const double visit = 20 + 2 + turn + 20;
  EXPECT_NEAR(bound.cul_de_sac_s, 20 + 4 * visit + 20 + 2, 1e-9);
  // (c) A's four pallets: the first lifted at 40 + 2 s, each next 5 + 2 s later, then on to the truck.
  EXPECT_NEAR(bound.production_s, 40 + 4 * 2 + 3 * 5 + turn + 40 + 2, 1e-9);
  EXPECT_DOUBLE_EQ(bound.value(), bound.cul_de_sac_s);
}

TEST(LowerBoundTest, NoVehiclesOrNoMissionsBoundNothing)
{
  const map_processing::LaneGraph graph = hub();
  EXPECT_DOUBLE_EQ(
    warehouse_model::tightTimeLowerBound(graph, order("Truck-1", "<pallet type=\"A\" quantity=\"1\"/>"), {}, 0).value(),
    0.0);
  EXPECT_DOUBLE_EQ(
    warehouse_model::tightTimeLowerBound(graph, order("Truck-9", "<pallet type=\"A\" quantity=\"1\"/>"), {}, 2).value(),
    0.0)
    << "a truck the map does not have: nothing that can be done";
}

TEST(LowerBoundTest, NeverAboveTheTimeOfARun)
{
  const map_processing::LaneGraph vmac = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(WAREHOUSIM_MAPS) + "/vmac2011.mif"), map_processing::GraphParams());
  const map_processing::LaneGraph small = hub();
  std::mt19937 rng(7);
  const char* supervisors[] = {"tpg", "modified_banker", "lookahead", "banker"};
  int runs = 0;
  for (int k = 0; k < 24; ++k)
  {
    const bool on_vmac = k % 3 != 2;
    const map_processing::LaneGraph& graph = on_vmac ? vmac : small;
    std::string pallets;
    const std::string types = on_vmac ? "ABC" : "A";
    for (char type : types)
      pallets += "<pallet type=\"" + std::string(1, type) + "\" quantity=\"" + std::to_string(1 + rng() % 3) + "\"/>";
    const std::string truck = on_vmac && rng() % 2 ? "Truck-2" : "Truck-1";
    const mission_planner::MissionPlan plan = order(truck, pallets);
    RunConfig config;
    config.scheduler.supervisor = supervisors[k % 4];
    config.planner.dispatch_busy = config.scheduler.supervisor == "tpg";
    config.vehicles = 1 + rng() % (on_vmac ? 4 : 2);
    config.sim.seed = static_cast<int>(k);
    const RunResult result = runBatch(graph, plan, config);
    ASSERT_TRUE(result.complete) << k;
    EXPECT_LE(result.metrics.lb_tight_s, result.metrics.time_s + 1e-6)
      << "run " << k << " (" << config.scheduler.supervisor << ", " << config.vehicles << " vehicles)";
    EXPECT_GE(result.metrics.lb_tight_s, result.metrics.lb_s * 0.5);
    ++runs;
  }
  EXPECT_EQ(runs, 24);
}

}  // namespace
}  // namespace warehousim
