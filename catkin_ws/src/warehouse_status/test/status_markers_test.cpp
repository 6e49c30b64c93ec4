#include "warehouse_status/status_markers.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_warehouse.h"

namespace warehouse_status
{
namespace
{
const visualization_msgs::Marker& marker(const visualization_msgs::MarkerArray& all, const std::string& ns)
{
  const auto it = std::find_if(all.markers.begin(), all.markers.end(),
                               [&](const visualization_msgs::Marker& m) { return m.ns == ns; });
  EXPECT_NE(it, all.markers.end()) << ns;
  return *it;
}

TEST(StatusMarkersTest, AVehicleAndItsLoadAreDrawnAtTheSizeTheLanesWereBuiltFor)
{
  map_processing::LaneGraph graph = testGraph();
  graph.setFootprint({0.762, 0.635, 1.2, 0.8});
  WarehouseState s;
  ASSERT_EQ(s.applyGraph(graph, "test"), "");
  VehicleReport loaded = at("agv_1", 1, VehicleMode::Moving);
  loaded.loaded = true;
  ASSERT_EQ(s.applyVehicleState(loaded, 1.0), "");
  const visualization_msgs::MarkerArray all = statusMarkers(s, ros::Time(1.0));
  EXPECT_DOUBLE_EQ(marker(all, "vehicles").scale.x, 0.762);
  EXPECT_DOUBLE_EQ(marker(all, "vehicles").scale.y, 0.635);
  const visualization_msgs::Marker& pallet = marker(all, "pallets");
  EXPECT_EQ(pallet.action, visualization_msgs::Marker::ADD);
  EXPECT_DOUBLE_EQ(pallet.scale.x, 1.2);
  EXPECT_DOUBLE_EQ(pallet.scale.y, 0.8);
}

}  // namespace
}  // namespace warehouse_status
