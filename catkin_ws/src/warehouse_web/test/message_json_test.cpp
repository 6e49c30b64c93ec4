#include <gtest/gtest.h>

#include "warehouse_web/message_json.h"

namespace warehouse_web
{
namespace
{
TEST(MessageJsonTest, TheFloorIsItsBlockedCellsAsRunsNotTheClearanceAround)
{
  nav_msgs::OccupancyGrid grid;
  grid.info.width = 5;
  grid.info.height = 2;
  grid.info.resolution = 0.5f;
  grid.info.origin.position.x = -1.0;
  grid.data = {100, 100, 99, 0, 100,  // row 0: two runs; 99 is clearance, not wall
               0,   0,   0,  0, 0};
  const nlohmann::json floor = floorJson(grid);
  EXPECT_EQ(floor["runs"], (nlohmann::json{{0, 0, 1}, {0, 4, 4}}));
  EXPECT_EQ(floor["origin_x"], -1.0);
  EXPECT_EQ(floor["resolution"], 0.5);
  grid.data.pop_back();  // a grid whose data does not fit its size has no runs, rather than a read past its end
  EXPECT_EQ(floorJson(grid)["runs"], nlohmann::json::array());
}

TEST(MessageJsonTest, TheGraphsNodesArcsAndBoundsAreThePagesMap)
{
  warehouse_msgs::WarehouseGraph graph;
  graph.map_name = "/maps/hall.mif";
  graph.vehicle_length = 1.0;
  warehouse_msgs::GraphNode a, b;
  a.id = 0;
  a.x = 1.0;
  a.y = 2.0;
  a.kind = warehouse_msgs::GraphNode::LOADING;
  a.name = "Loading-A";
  a.pallet_type = "A";
  b.id = 1;
  b.x = 5.0;
  b.y = 2.0;
  b.kind = warehouse_msgs::GraphNode::UNLOADING;
  b.name = "Truck-1";
  graph.nodes = {a, b};
  warehouse_msgs::GraphArc arc;
  arc.id = 0;
  arc.from = 0;
  arc.to = 1;
  arc.oneway = true;
  arc.capacity = 1;
  geometry_msgs::Point p, q, r;
  p.x = 1.0;
  p.y = 2.0;
  q.x = 3.0;
  q.y = 6.0;
  r.x = 5.0;
  r.y = 2.0;
  arc.points = {p, q, r};
  graph.arcs = {arc};
  const nlohmann::json map = graphJson(graph);
  EXPECT_EQ(map["nodes"][0]["kind"], "loading");
  EXPECT_EQ(map["nodes"][1]["kind"], "unloading");
  EXPECT_EQ(map["arcs"][0]["points"][1], (nlohmann::json{3.0, 6.0}));
  EXPECT_EQ(map["bounds"], (nlohmann::json{{"min_x", 0.0}, {"min_y", 1.0}, {"max_x", 6.0}, {"max_y", 7.0}}));
  EXPECT_EQ(map["vehicle"]["length"], 1.0);
  EXPECT_EQ(map["map_name"], "hall");
  EXPECT_EQ(map["arcs"][0]["oneway"], true);  // a JSON boolean, not the message's uint8
}

TEST(MessageJsonTest, VehiclesAreNamedStates)
{
  warehouse_msgs::VehicleStateArray states;
  states.vehicles.resize(2);
  states.vehicles[0].vehicle = "agv_1";
  states.vehicles[0].state = warehouse_msgs::VehicleState::LIFTING;
  states.vehicles[0].granted_arcs = {3, 4};
  states.vehicles[1].vehicle = "agv_2";
  states.vehicles[1].state = 42;
  const nlohmann::json vehicles = vehiclesJson(states);
  EXPECT_EQ(vehicles[0]["state"], "lifting");
  EXPECT_EQ(vehicles[0]["granted"], (nlohmann::json{3, 4}));
  EXPECT_EQ(vehicles[1]["state"], "unknown");
  EXPECT_EQ(vehicles[0]["loaded"], false);
  for (std::uint8_t s = 0; s <= warehouse_msgs::VehicleState::OFFLINE; ++s)
    EXPECT_NE(stateName(s), "unknown");
}

warehouse_msgs::Mission mission(std::uint32_t id, const std::string& truck, std::uint32_t group, std::uint32_t stop)
{
  warehouse_msgs::Mission m;
  m.id = id;
  m.pallet_type = "ABC"[id % 3];
  m.output_station = truck;
  m.group = group;
  m.stop = stop;
  return m;
}

TEST(MessageJsonTest, ATruckTakesNextTheGroupOfItsEarliestMissionNotDone)
{
  warehouse_msgs::WarehouseStatus status;
  status.trucks.resize(1);
  status.trucks[0].name = "Truck-1";
  status.trucks[0].ordered = 4;
  status.trucks[0].loaded = 1;
  status.trucks[0].pallet_types = {"A"};
  status.trucks[0].stops = {2};
  status.done_ids = {0};
  status.undeliverable_ids = {1};
  status.metrics.pallets = 1;
  std::map<std::uint32_t, warehouse_msgs::Mission> missions;
  for (const warehouse_msgs::Mission& m :
       {mission(0, "Truck-1", 0, 2), mission(1, "Truck-1", 0, 2), mission(2, "Truck-1", 1, 1),
        mission(3, "Truck-1", 1, 1), mission(4, "Truck-1", 2, 1), mission(5, "Truck-2", 0, 1)})
    missions[m.id] = m;
  const nlohmann::json json = statusJson(status, missions);
  const nlohmann::json& truck = json["trucks"][0];
  EXPECT_EQ(truck["pallets"], (nlohmann::json{{{"type", "A"}, {"stop", 2}}}));
  ASSERT_EQ(truck["next"].size(), 2u);
  EXPECT_EQ(truck["next"][0]["mission"], 2);
  EXPECT_EQ(truck["next"][1]["mission"], 3);
  EXPECT_EQ(json["metrics"]["pallets"], 1);
  EXPECT_EQ(json["missions"]["done"], 0);
  EXPECT_EQ(json["metrics"]["complete"], false);
}

}  // namespace
}  // namespace warehouse_web
