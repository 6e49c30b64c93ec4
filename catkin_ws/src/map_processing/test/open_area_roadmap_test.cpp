#include "map_processing/open_area_roadmap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "graph_checks.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
/// Two 20 x 20 m rooms joined by a 3 m corridor through a 6 m wall: loading stations along room A's
/// top wall, docks along its left wall, trucks along room B's right wall (issue 15's two-room case).
Floorplan twoRooms()
{
  Floorplan plan;
  plan.source = "two_rooms.mif";
  plan.rooms = {rectangle(0, 0, 46, 20)};
  plan.obstacles = {rectangle(20, 0, 26, 8.5), rectangle(20, 11.5, 26, 20)};
  for (int k = 0; k < 3; ++k)
    plan.stations.push_back(station(StationKind::Loading, std::string("Loading-") + "ABC"[k], 4.0 + 6.0 * k, 19.3));
  for (int k = 0; k < 2; ++k)
    plan.stations.push_back(station(StationKind::Unloading, "Truck-" + std::to_string(k + 1), 45.3, 14.0 - 8.0 * k));
  for (int k = 0; k < 4; ++k)
    plan.stations.push_back(station(StationKind::Dock, "Dock-" + std::to_string(k + 1), 0.7, 3.0 + 4.0 * k));
  return plan;
}

int nodesIn(const LaneGraph& graph, double x0, double x1)
{
  int count = 0;
  for (const LaneNode& n : graph.nodes())
    count += n.kind == NodeKind::Intersection && n.position.x > x0 && n.position.x < x1 ? 1 : 0;
  return count;
}

TEST(OpenAreaRoadmap, OpenCellsAreTheRoomsNotTheCorridor)
{
  const Floorplan plan = twoRooms();
  GraphParams params;
  params.open_area_roadmaps = true;
  const ClearanceGrid grid(plan, params.resolution);
  const std::vector<std::uint8_t> open = openAreaCells(grid, params);
  auto at = [&](double x, double y)
  {
    int i = 0, j = 0;
    EXPECT_TRUE(grid.cellOf({x, y}, i, j));
    return open[static_cast<std::size_t>(j) * grid.width() + i] != 0;
  };
  EXPECT_TRUE(at(10, 10));
  EXPECT_TRUE(at(36, 10));
  EXPECT_TRUE(at(1.0, 1.0));  // in a corner, within 1.5 x 2.5 m of a free disc
  EXPECT_FALSE(at(0.3, 10));  // too close to the wall for the vehicle
  EXPECT_FALSE(at(23, 10));   // the corridor: 1.5 m to its sides
}

TEST(OpenAreaRoadmap, TwoRoomsGetALatticeEachJoinedThroughTheCorridor)
{
  const Floorplan plan = twoRooms();
  GraphParams params;
  params.open_area_roadmaps = true;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  EXPECT_EQ(result.components, 1);
  expectSoundArcs(result, params);
  expectStationsAttached(result.graph, plan);
  // A lattice of 3 m in each room: several junctions, not one hub.
  EXPECT_GE(nodesIn(result.graph, 0, 20), 12);
  EXPECT_GE(nodesIn(result.graph, 26, 46), 12);
  // Lattice lanes are straight and 3 m long (or joined at degree-2 nodes into multiples of it).
  int lattice = 0;
  for (const LaneArc& arc : result.graph.arcs())
    lattice += arc.points.size() == 2 && std::fabs(arc.length - params.roadmap_pitch) < 1e-6 ? 1 : 0;
  EXPECT_GE(lattice, 20);
  // Every station reaches every other.
  for (const LaneNode& a : result.graph.nodes())
    for (const LaneNode& b : result.graph.nodes())
      if (a.kind != NodeKind::Intersection && b.kind != NodeKind::Intersection)
      {
        EXPECT_TRUE(std::isfinite(result.graph.shortestPath(a.id, b.id).length)) << a.name << " -> " << b.name;
      }
}

TEST(OpenAreaRoadmap, TheParameterKeepsTheSkeletonAndBadValuesAreRefused)
{
  const Floorplan plan = twoRooms();
  GraphParams params;
  params.useSingleLanes();
  const LaneBuildResult skeleton = buildLaneGraphWithGrid(plan, params);
  EXPECT_LE(nodesIn(skeleton.graph, 0, 20), 3);
  GraphParams bad;
  bad.open_area_roadmaps = true;
  bad.roadmap_pitch = 1.0;
  EXPECT_EQ(bad.validate().substr(0, bad.validate().find(':')), "roadmap_pitch");
  bad = GraphParams();
  bad.open_area_clearance = 0.2;
  EXPECT_EQ(bad.validate().substr(0, bad.validate().find(':')), "open_area_clearance");
}

}  // namespace
}  // namespace map_processing
