#include <gtest/gtest.h>

#include <cmath>

#include "map_processing/graph_conversion.h"

namespace map_processing
{
namespace
{
LaneGraph smallGraph()
{
  LaneGraph graph;
  const NodeId dock = graph.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const NodeId cross = graph.addNode({4, 0});
  const NodeId loading = graph.addNode({4, 3}, NodeKind::Loading, "Loading-A", "A");
  graph.addArc(dock, cross, {{0, 0}, {2, 0.5}, {4, 0}}, 2, false);
  graph.addArc(cross, loading, {{4, 0}, {4, 3}}, 1, true);
  return graph;
}

TEST(GraphConversionTest, RoundTripKeepsEverything)
{
  const LaneGraph graph = smallGraph();
  const warehouse_msgs::WarehouseGraph message = toMessage(graph, "small");
  EXPECT_EQ(message.header.frame_id, "map");
  EXPECT_EQ(message.nodes[2].kind, warehouse_msgs::GraphNode::LOADING);
  const LaneGraph back = fromMessage(message);
  ASSERT_EQ(back.nodes().size(), 3u);
  ASSERT_EQ(back.arcs().size(), 2u);
  EXPECT_EQ(back.node(2).name, "Loading-A");
  EXPECT_EQ(back.node(2).pallet_type, "A");
  EXPECT_EQ(back.node(0).kind, NodeKind::Dock);
  EXPECT_DOUBLE_EQ(back.arc(0).length, graph.arc(0).length);
  EXPECT_EQ(back.arc(0).points.size(), 3u);
  EXPECT_EQ(back.arc(0).capacity, 2u);
  EXPECT_TRUE(back.arc(1).oneway);
  EXPECT_NEAR(back.shortestPath(0, 2).length, graph.shortestPath(0, 2).length, 1e-12);
}

// The vehicle spec travels with the lanes: the footprint they were built for and how the vehicles move.
TEST(GraphConversionTest, TheVehicleSpecGoesWithTheGraph)
{
  LaneGraph graph = smallGraph();
  graph.setFootprint({0.9, 0.7, 1.2, 0.8});
  graph.setMotion({0.417, 1.5, 0.6, 2.5, 3.0});
  const LaneGraph back = fromMessage(toMessage(graph, "small"));
  EXPECT_DOUBLE_EQ(back.footprint().vehicle_length, 0.9);
  EXPECT_DOUBLE_EQ(back.footprint().load_width, 0.8);
  EXPECT_DOUBLE_EQ(back.motion().speed, 0.417);
  EXPECT_DOUBLE_EQ(back.motion().yaw_rate, 1.5);
  EXPECT_DOUBLE_EQ(back.motion().turn_threshold, 0.6);
  EXPECT_DOUBLE_EQ(back.motion().lift_up_s, 2.5);
  EXPECT_DOUBLE_EQ(back.motion().liftS(), 3.0);

  EXPECT_EQ(back.motion().differences(graph.motion()), "");
  EXPECT_EQ(back.motion().differences(map_processing::VehicleMotion()),
            "vehicle_speed 0.417 against 0.5, vehicle_yaw_rate 1.5 against 1, vehicle_turn_threshold 0.6 against 0.05, "
            "lift_up_s 2.5 against 2, lift_down_s 3 against 2");

  // A graph without it (a publisher that never set it: zeros) is refused by the field's name.
  warehouse_msgs::WarehouseGraph message = toMessage(graph, "small");
  message.vehicle_speed = 0.0;
  try
  {
    fromMessage(message);
    FAIL() << "a graph with speed 0 was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("graph message: vehicle_speed: must be a positive", 0), 0u) << e.what();
  }
  message = toMessage(graph, "small");
  message.lift_down_s = std::nan("");
  EXPECT_THROW(fromMessage(message), std::invalid_argument);
}

TEST(GraphConversionTest, BadMessagesAreNamed)
{
  warehouse_msgs::WarehouseGraph message = toMessage(smallGraph(), "small");
  message.nodes[1].id = 7;
  EXPECT_THROW(fromMessage(message), std::invalid_argument);

  message = toMessage(smallGraph(), "small");
  message.arcs[1].to = 42;
  try
  {
    fromMessage(message);
    FAIL() << "an arc to a missing node was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("arc 1"), std::string::npos) << e.what();
  }

  message = toMessage(smallGraph(), "small");
  message.nodes[0].kind = 9;
  EXPECT_THROW(fromMessage(message), std::invalid_argument);
}

TEST(GraphConversionTest, OccupancyGridHasTheGridLayout)
{
  std::vector<std::uint8_t> blocked(6 * 4, 0);
  blocked[0] = 1;
  const ClearanceGrid grid(6, 4, 0.5, {1.0, 2.0}, blocked);
  const nav_msgs::OccupancyGrid message = toOccupancyGrid(grid, 0.0);
  EXPECT_EQ(message.info.width, 6u);
  EXPECT_EQ(message.info.height, 4u);
  EXPECT_FLOAT_EQ(message.info.resolution, 0.5f);
  EXPECT_DOUBLE_EQ(message.info.origin.position.x, 1.0);
  ASSERT_EQ(message.data.size(), 24u);
  EXPECT_EQ(message.data[0], 100);
}

TEST(GraphConversionTest, MarkersCoverLanesNodesAndLabels)
{
  const visualization_msgs::MarkerArray markers = toMarkers(smallGraph());
  int lanes = 0, labels = 0;
  for (const auto& marker : markers.markers)
  {
    lanes += marker.ns == "lanes";
    labels += marker.ns == "labels";
  }
  EXPECT_EQ(lanes, 2);
  EXPECT_EQ(labels, 2);
}

}  // namespace
}  // namespace map_processing
