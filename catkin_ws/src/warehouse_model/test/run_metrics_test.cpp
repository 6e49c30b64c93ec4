#include <gtest/gtest.h>
#include <mission_planner/truck_order.h>

#include "warehouse_model/run_metrics.h"

namespace warehouse_model
{
namespace
{
mission_planner::MissionPlan s2Truck2()
{
  return mission_planner::makeMissions({mission_planner::parseTruckOrder(
    "<truckOrder truck=\"Truck-2\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/><pallet type=\"B\" "
    "quantity=\"1\"/></stop><stop id=\"2\"><pallet type=\"A\" quantity=\"1\"/><pallet type=\"C\" quantity=\"2\"/>"
    "</stop><stop id=\"3\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>",
    "t2.xml")});
}

TEST(RunMetricsTest, LoadingSequenceInTableTwoNotation)
{
  // Loaded A | A C C | B A: Table II reads it from the door, stop 1 first: "AB-CCA-A".
  std::vector<Delivery> deliveries;
  for (const char* type : {"A", "A", "C", "C", "B", "A"})
    deliveries.push_back({"Truck-2", type, static_cast<int>(deliveries.size()), 0, 0.0});
  EXPECT_EQ(loadingSequences(deliveries, s2Truck2()).at("Truck-2"), "AB-CCA-A");
}

TEST(RunMetricsTest, MetricsLineHasEveryField)
{
  RunMetrics m;
  m.distance_m = 818;
  m.time_s = 411;
  m.pallets = 12;
  EXPECT_EQ(metricsLine(m),
            "distance_m=818.0 time_s=411.0 pallets=12 idle_pct=0.00 waiting_pct=0.00 deadlocks=0 collisions=0 "
            "order_violations=0 lb_s=0.0 lb_tight_s=0.0");
}

TEST(RunMetricsTest, VehicleSharesAreMeansOverTheFleet)
{
  RunMetrics m;
  addVehicleShares(m, 10.0, 20.0, 2.0);
  EXPECT_EQ(m.idle_pct, 0.0) << "no time yet";
  m.time_s = 100.0;
  addVehicleShares(m, 10.0, 20.0, 2.0);
  addVehicleShares(m, 30.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(m.idle_pct, 20.0);
  EXPECT_DOUBLE_EQ(m.waiting_pct, 10.0);
}

TEST(RunMetricsTest, LowerBoundCoversLoadedWork)
{
  map_processing::LaneGraph graph;
  using map_processing::NodeKind;
  const auto dock = graph.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const auto loading = graph.addNode({10, 0}, NodeKind::Loading, "Loading-A", "A");
  const auto truck = graph.addNode({30, 0}, NodeKind::Unloading, "Truck-1");
  graph.addArc(dock, loading, {}, 1, false);
  graph.addArc(loading, truck, {}, 1, false);
  const mission_planner::MissionPlan plan = mission_planner::makeMissions({mission_planner::parseTruckOrder(
    "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"4\"/></stop></truckOrder>", "t.xml")});
  TimingModel params;  // 0.5 m/s, 2 s lifts, 5 s production
  // (a) 4 x (20 m / 0.5 + 4 s) over 2 vehicles = 88 s; (b) 30 m / 0.5 + 4 = 64 s; (c) 3 x 7 + 2 = 23 s.
  EXPECT_DOUBLE_EQ(timeLowerBound(graph, plan, params, 2), 88.0);
  EXPECT_DOUBLE_EQ(timeLowerBound(graph, plan, params, 8), 64.0);
}

}  // namespace
}  // namespace warehouse_model
