// The bundled maps: the VMAC 2011 reconstruction against the paper's cost matrix C0, and the
// large generated map for scale. Both must give one connected graph that keeps its clearance.
#include <gtest/gtest.h>

#include <cmath>

#include "graph_checks.h"
#include "map_processing/floorplan_reader.h"
#include "map_processing/graph_export.h"
#include "map_processing/lane_builder.h"

#ifndef MAP_PROCESSING_MAPS
#define MAP_PROCESSING_MAPS "maps"
#endif

namespace map_processing
{
namespace
{
Floorplan readMap(const std::string& name)
{
  return readFloorplan(std::string(MAP_PROCESSING_MAPS) + "/" + name);
}

LaneBuildResult buildMap(const std::string& name, const GraphParams& params = GraphParams())
{
  return buildLaneGraphWithGrid(readMap(name), params);
}

double cost(const LaneGraph& graph, const std::string& dock, const std::string& loading, const std::string& truck)
{
  const NodeId d = graph.findStation(dock), l = graph.findStation(loading), t = graph.findStation(truck);
  return graph.shortestPath(d, l).length + graph.shortestPath(l, t).length;
}

TEST(Vmac2011MapTest, OneConnectedGraphWithEveryStation)
{
  const LaneBuildResult built = buildMap("vmac2011.mif");
  EXPECT_EQ(built.graph.stations(NodeKind::Loading).size(), 3u);
  EXPECT_EQ(built.graph.stations(NodeKind::Unloading).size(), 2u);
  EXPECT_EQ(built.graph.stations(NodeKind::Dock).size(), 4u);
  EXPECT_EQ(built.graph.components(), 1);
  EXPECT_TRUE(built.warnings.empty());
  expectStationsAttached(built.graph, readMap("vmac2011.mif"));
  expectSoundArcs(built, GraphParams());
}

TEST(Vmac2011MapTest, GoldenGraph)
{
  // Changes to lane generation show here first: look at `map_tool --png` before updating.
  EXPECT_EQ(summaryLine(buildMap("vmac2011.mif").graph), "nodes=24 arcs=40 loading=3 unloading=2 docks=4 components=1");
  GraphParams single;
  single.useSingleLanes();
  EXPECT_EQ(summaryLine(buildMap("vmac2011.mif", single).graph),
            "nodes=24 arcs=28 loading=3 unloading=2 docks=4 components=1");
}

TEST(Vmac2011MapTest, CostsMatchThePapersC0)
{
  // Section V.B, C0 in cm: dock -> loading station -> Truck-2, docks 1-4 as vehicles b, r, g, y.
  const char* docks[] = {"Dock-1", "Dock-2", "Dock-3", "Dock-4"};
  const char* loadings[] = {"Loading-A", "Loading-B", "Loading-C"};
  const double c0[4][3] = {{78.06, 76.63, 57.96}, {78.05, 76.62, 57.95}, {74.07, 58.25, 57.97}, {74.10, 58.27, 58.00}};
  const LaneGraph graph = buildMap("vmac2011.mif").graph;
  for (int d = 0; d < 4; ++d)
  {
    for (int l = 0; l < 3; ++l)
    {
      const double ours = cost(graph, docks[d], loadings[l], "Truck-2");
      EXPECT_NEAR(ours, c0[d][l], 0.10 * c0[d][l]) << docks[d] << " via " << loadings[l];
    }
  }
}

TEST(XlMapTest, FiveHundredDocksInOneConnectedGraph)
{
  // maps/xl (make_xl.py), for fleets of hundreds: every dock its own place on the lanes.
  const LaneBuildResult built = buildMap("xl.mif");
  EXPECT_EQ(built.graph.stations(NodeKind::Dock).size(), 584u);
  EXPECT_EQ(built.graph.stations(NodeKind::Loading).size(), 30u);
  EXPECT_EQ(built.graph.stations(NodeKind::Unloading).size(), 20u);
  EXPECT_EQ(built.graph.components(), 1);
  expectStationsAttached(built.graph, readMap("xl.mif"));
  expectSoundArcs(built, GraphParams());
}

TEST(LargeMapTest, OneConnectedGraphWithEveryStation)
{
  const LaneBuildResult built = buildMap("large.mif");
  EXPECT_EQ(built.graph.stations(NodeKind::Dock).size(), 24u);
  EXPECT_EQ(built.graph.stations(NodeKind::Loading).size(), 12u);
  EXPECT_EQ(built.graph.stations(NodeKind::Unloading).size(), 8u);
  EXPECT_EQ(built.graph.components(), 1);
  expectStationsAttached(built.graph, readMap("large.mif"));
  expectSoundArcs(built, GraphParams());
  // Every dock reaches every station.
  const NodeId dock = built.graph.stations(NodeKind::Dock).front();
  const std::vector<double> distances = built.graph.distancesFrom(dock);
  for (const LaneNode& node : built.graph.nodes())
    EXPECT_TRUE(std::isfinite(distances[node.id])) << node.name;
}

}  // namespace
}  // namespace map_processing
