// The rviz view of routes and grants: one thin and one thick line list per vehicle, from the arcs' polylines.
#include <gtest/gtest.h>

#include "task_scheduler/route_markers.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;

TEST(RouteMarkers, RouteAndGrantsPerVehicleFromArcPolylines)
{
  map_processing::LaneGraph graph;
  const auto a = graph.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const auto b = graph.addNode({4, 0});
  const auto c = graph.addNode({4, 4}, NodeKind::Unloading, "Truck-1");
  graph.addArc(a, b, {{0, 0}, {2, 0.5}, {4, 0}}, 1, false);
  graph.addArc(b, c, {}, 1, false);

  warehouse_msgs::VehicleStateArray states;
  states.vehicles.resize(2);
  states.vehicles[0].route_arcs = {0, 1};
  states.vehicles[0].granted_arcs = {0};
  states.vehicles[1].route_arcs = {1, 99};  // 99: not in this graph, skipped

  const visualization_msgs::MarkerArray m = routeMarkers(graph, states);
  ASSERT_EQ(m.markers.size(), 5u);
  EXPECT_EQ(m.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(m.markers[1].ns, "route");
  EXPECT_EQ(m.markers[1].points.size(), 6u);  // two segments of arc 0, one of arc 1
  EXPECT_EQ(m.markers[2].ns, "granted");
  EXPECT_EQ(m.markers[2].points.size(), 4u);
  EXPECT_DOUBLE_EQ(m.markers[2].points[1].y, 0.5);
  EXPECT_GT(m.markers[2].scale.x, m.markers[1].scale.x);
  EXPECT_EQ(m.markers[3].points.size(), 2u);
  EXPECT_TRUE(m.markers[4].points.empty());
  EXPECT_NE(m.markers[1].color.r, m.markers[3].color.r);
  for (const auto& marker : m.markers)
    EXPECT_EQ(marker.header.frame_id, "map");
}

}  // namespace
}  // namespace task_scheduler
