#include "map_processing/lane_builder.h"
#include "graph_checks.h"
#include "map_processing/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace map_processing
{
namespace
{
/// Hall of 30 x 20 m with two rows of three racks, docks at the bottom, loading stations at the
/// left, trucks at the top.
Floorplan rackHall()
{
  Floorplan plan;
  plan.source = "racks.mif";
  plan.rooms = {rectangle(0, 0, 30, 20)};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 2; ++r)
      plan.obstacles.push_back(rectangle(5 + 8 * c, 6 + 6 * r, 11 + 8 * c, 7.5 + 6 * r));
  for (int k = 0; k < 3; ++k)
    plan.stations.push_back(station(StationKind::Loading, std::string("Loading-") + "ABC"[k], 1.0, 5.0 + 5.0 * k));
  for (int k = 0; k < 2; ++k)
    plan.stations.push_back(station(StationKind::Unloading, "Truck-" + std::to_string(k + 1), 10.0 + 10.0 * k, 19.2));
  for (int k = 0; k < 5; ++k)
    plan.stations.push_back(station(StationKind::Dock, "Dock-" + std::to_string(k + 1), 6.0 + 4.0 * k, 0.8));
  return plan;
}

TEST(LaneBuilder, StraightCorridorWithADockAtEachEnd)
{
  Floorplan plan;
  plan.source = "corridor.mif";
  plan.rooms = {rectangle(0, 0, 12, 2)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.6, 1.0), station(StationKind::Dock, "Dock-2", 11.4, 1.0)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(graph.nodes().size(), 2u);
  EXPECT_EQ(graph.arcs().size(), 1u);
  EXPECT_EQ(result.components, 1);
  EXPECT_EQ(graph.components(), 1);
  EXPECT_TRUE(result.warnings.empty());
  const GraphPath path = graph.shortestPath(graph.findStation("Dock-1"), graph.findStation("Dock-2"));
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(path.length, 10.8, 0.2);
  ASSERT_EQ(graph.stations(NodeKind::Dock).size(), 2u);
  EXPECT_EQ(graph.node(graph.stations(NodeKind::Dock)[0]).name, "Dock-1");  // file order
  EXPECT_EQ(graph.arcs()[0].capacity, arcCapacity(graph.arcs()[0].length, params));
  EXPECT_EQ(graph.arcs()[0].capacity, 8u);  // floor(10.8 / 1.262)
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, LCorridor)
{
  Floorplan plan;
  plan.source = "l.mif";
  plan.rooms = {rectangle(0, 0, 12, 2.5), rectangle(9.5, 0, 12, 12)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.7, 1.25),
                   station(StationKind::Loading, "Loading-A", 10.75, 11.3)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  EXPECT_TRUE(intersectionsOfDegree(graph, 3).empty());
  // No dead ends but the stations.
  for (const LaneNode& node : graph.nodes())
  {
    if (node.kind == NodeKind::Intersection)
    {
      EXPECT_GE(degree(graph, node.id), 2u);
    }
  }
  const GraphPath path = graph.shortestPath(graph.findStation("Dock-1"), graph.findStation("Loading-A"));
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(path.length, (10.75 - 0.7) + (11.3 - 1.25), 0.6);
  EXPECT_EQ(graph.node(graph.findStation("Loading-A")).kind, NodeKind::Loading);
  EXPECT_EQ(graph.node(graph.findStation("Loading-A")).pallet_type, "A");
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, TJunctionGivesOneJunctionOfDegreeThree)
{
  Floorplan plan;
  plan.source = "t.mif";
  plan.rooms = {rectangle(0, 0, 20, 2.4), rectangle(8.8, 2.4, 11.2, 10)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.7, 1.2), station(StationKind::Dock, "Dock-2", 19.3, 1.2),
                   station(StationKind::Unloading, "Truck-1", 10.0, 9.3)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  const std::vector<NodeId> junctions = intersectionsOfDegree(graph, 3);
  ASSERT_EQ(junctions.size(), 1u);
  EXPECT_EQ(degree(graph, junctions[0]), 3u);
  EXPECT_NEAR(graph.node(junctions[0]).position.x, 10.0, 0.3);
  EXPECT_EQ(graph.nodes().size(), 4u);
  EXPECT_EQ(graph.arcs().size(), 3u);
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, RingAroundAnObstacleGivesACycle)
{
  Floorplan plan;
  plan.source = "ring.mif";
  plan.rooms = {rectangle(0, 0, 20, 14)};
  plan.obstacles = {rectangle(3, 3, 17, 11)};
  // Off the ring's centre line, so that both get approach arcs.
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.8, 7.0), station(StationKind::Dock, "Dock-2", 19.2, 7.0)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  // A connected graph with as many arcs as nodes has exactly one cycle.
  EXPECT_EQ(laneCount(graph), graph.nodes().size());
  const NodeId a = graph.findStation("Dock-1");
  const NodeId b = graph.findStation("Dock-2");
  const std::vector<GraphPath> paths = graph.kShortestPaths(a, b, 3);
  ASSERT_EQ(paths.size(), 2u);  // round either side
  // On one-way lanes (right-hand traffic) one way round runs on the outer lanes of two corners, the other on
  // the inner ones: 4 x the lane's offset (0.55 m) longer per corner.
  EXPECT_NEAR(paths[0].length, paths[1].length, 1.0 + 2 * 4 * 0.5 * params.defaultLaneSeparation());
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, RingWithoutJunctionIsSplitIntoArcs)
{
  Floorplan plan;
  plan.source = "ring1.mif";
  plan.rooms = {rectangle(0, 0, 20, 14)};
  plan.obstacles = {rectangle(3, 3, 17, 11)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.8, 7.0)};  // one station: one junction on the ring
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  EXPECT_EQ(result.components, 1);
  EXPECT_EQ(laneCount(result.graph), result.graph.nodes().size());
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, HallWithRacksIsOneComponentWithEveryStation)
{
  const Floorplan plan = rackHall();
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  EXPECT_EQ(graph.components(), 1);
  expectStationsAttached(graph, plan);
  expectSoundArcs(result, params);
  EXPECT_EQ(graph.stations(NodeKind::Loading).size(), 3u);
  EXPECT_EQ(graph.stations(NodeKind::Unloading).size(), 2u);
  EXPECT_EQ(graph.stations(NodeKind::Dock).size(), 5u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_EQ(graph.node(graph.stations(NodeKind::Dock)[k]).name, "Dock-" + std::to_string(k + 1));

  // Clean: no dead-end intersections, no degree-2 intersections but those splitting parallel
  // arcs, no two junctions closer than a vehicle length.
  for (const LaneNode& node : graph.nodes())
  {
    if (node.kind != NodeKind::Intersection)
      continue;
    EXPECT_GE(degree(graph, node.id), 3u) << "intersection " << node.id;
    for (const LaneNode& other : graph.nodes())
    {
      if (other.id != node.id && other.kind == NodeKind::Intersection)
      {
        EXPECT_GE(distance(node.position, other.position), params.mergeDistance()) << node.id << " and " << other.id;
      }
    }
  }
  for (const LaneArc& arc : graph.arcs())
  {
    if (graph.node(arc.from).kind == NodeKind::Intersection && graph.node(arc.to).kind == NodeKind::Intersection)
    {
      EXPECT_GE(arc.length, params.mergeDistance()) << "arc " << arc.id;
    }
  }
}

TEST(LaneBuilder, StationInsideAnObstacleThrowsNamingIt)
{
  Floorplan plan = rackHall();
  plan.stations.push_back(station(StationKind::Dock, "Dock-9", 8.0, 6.7));
  try
  {
    buildLaneGraph(plan, GraphParams());
    FAIL() << "no GraphBuildError";
  }
  catch (const GraphBuildError& error)
  {
    EXPECT_NE(std::string(error.what()).find("racks.mif: station Dock-9"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("inside an obstacle"), std::string::npos) << error.what();
    EXPECT_EQ(error.subject(), "station Dock-9");
    EXPECT_EQ(error.source(), "racks.mif");
  }
}

TEST(LaneBuilder, StationTooCloseToAWallThrowsNamingIt)
{
  Floorplan plan = rackHall();
  plan.stations.push_back(station(StationKind::Unloading, "Truck-7", 15.0, 19.8));
  try
  {
    buildLaneGraph(plan, GraphParams());
    FAIL() << "no GraphBuildError";
  }
  catch (const GraphBuildError& error)
  {
    EXPECT_NE(std::string(error.what()).find("racks.mif: station Truck-7 is too close"), std::string::npos)
      << error.what();
  }
}

TEST(LaneBuilder, StationOutsideEveryRoomThrows)
{
  Floorplan plan = rackHall();
  plan.stations.push_back(station(StationKind::Dock, "Dock-8", 40.0, 5.0));
  EXPECT_THROW(buildLaneGraph(plan, GraphParams()), GraphBuildError);
}

TEST(LaneBuilder, StationInASealedRoomGivesASecondComponent)
{
  // Decision: a sealed room with lanes of its own is reported, not thrown: the graph gets a
  // second component (and a warning naming its stations).
  Floorplan plan = rackHall();
  plan.rooms.push_back(rectangle(40, 0, 50, 3));
  plan.stations.push_back(station(StationKind::Dock, "Dock-6", 41.0, 1.5));
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  EXPECT_EQ(result.components, 2);
  EXPECT_EQ(result.graph.components(), 2);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("{Dock-6}"), std::string::npos) << result.warnings[0];
  expectStationsAttached(result.graph, plan);
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, StationWithoutClearApproachThrows)
{
  // A sealed pocket between two wall lines, wide enough for the station (clearance 0.45 m of
  // 0.42 m needed) but not for a lane of its own (which needs one cell more), so the station
  // sees no lane it could reach.
  Floorplan plan;
  plan.source = "pocket.mif";
  plan.rooms = {rectangle(0, 0, 12, 2)};
  plan.wall_lines = {{{8.0, 0.0}, {8.0, 2.0}}, {{8.95, 0.0}, {8.95, 2.0}}};
  plan.stations = {station(StationKind::Dock, "Dock-1", 1.0, 1.0), station(StationKind::Dock, "Dock-2", 8.475, 1.0)};
  try
  {
    buildLaneGraph(plan, GraphParams());
    FAIL() << "no GraphBuildError";
  }
  catch (const GraphBuildError& error)
  {
    EXPECT_NE(std::string(error.what()).find("pocket.mif: station Dock-2 cannot be connected to the lane network"),
              std::string::npos)
      << error.what();
    EXPECT_NE(std::string(error.what()).find("no clear approach"), std::string::npos) << error.what();
  }
}

TEST(LaneBuilder, DuplicateStationNameThrows)
{
  Floorplan plan = rackHall();
  plan.stations.push_back(plan.stations.front());
  plan.stations.back().position = {28.0, 10.0};
  EXPECT_THROW(buildLaneGraph(plan, GraphParams()), GraphBuildError);
}

TEST(LaneBuilder, ExplicitLanesCrossingGiveAJunction)
{
  Floorplan plan;
  plan.source = "cross.mif";
  plan.rooms = {rectangle(0, 0, 20, 20)};
  plan.lanes = {{{2, 10}, {18, 10}}, {{10, 2}, {10, 18}}};
  plan.stations = {station(StationKind::Dock, "Dock-1", 2, 10), station(StationKind::Dock, "Dock-2", 18, 11),
                   station(StationKind::Loading, "Loading-A", 10, 2),
                   station(StationKind::Unloading, "Truck-1", 10, 18)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  const std::vector<NodeId> junctions = intersectionsOfDegree(graph, 4);
  ASSERT_EQ(junctions.size(), 1u);
  EXPECT_NEAR(distance(graph.node(junctions[0]).position, {10, 10}), 0.0, 1e-9);
  // Dock-1 sits on its lane's end, so that end is the station; Dock-2 is 1 m off the other end.
  EXPECT_EQ(degree(graph, graph.findStation("Dock-1")), 1u);
  EXPECT_EQ(graph.node(graph.otherEnd(graph.outArcs(graph.findStation("Dock-1"))[0], graph.findStation("Dock-1"))).id,
            junctions[0]);
  expectStationsAttached(graph, plan);
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, ExplicitLanesJoinAtSharedEndpointsAndTouchingEnds)
{
  Floorplan plan;
  plan.source = "joined.mif";
  plan.rooms = {rectangle(0, 0, 20, 20)};
  plan.lanes = {
    {{2, 2}, {10, 2}},
    {{10.05, 2.03}, {18, 2}, {18, 18}},  // starts within the snap tolerance of lane 0's end
    {{10, 2.06}, {10, 15}},              // starts on lane 0's end too
    {{18.04, 10}, {5, 10}},              // ends short of lane 1's interior: a T
  };
  plan.stations = {station(StationKind::Dock, "Dock-1", 2, 3)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  const LaneGraph& graph = result.graph;
  EXPECT_EQ(result.components, 1);
  std::size_t junctions = 0;
  for (const LaneNode& node : graph.nodes())
    if (node.kind == NodeKind::Intersection && degree(graph, node.id) == 3)
    {
      ++junctions;
      const bool shared_end = distance(node.position, {10, 2}) < 0.1;
      const bool tee = distance(node.position, {18, 10}) < 0.1;
      EXPECT_TRUE(shared_end || tee) << node.position.x << ", " << node.position.y;
    }
  EXPECT_EQ(junctions, 2u);
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, ExplicitLanesMeetingEndToEndBecomeOneArc)
{
  Floorplan plan;
  plan.source = "chain.mif";
  plan.rooms = {rectangle(0, 0, 20, 10)};
  plan.lanes = {{{2, 5}, {10, 5}}, {{10.03, 5}, {14, 7}, {18, 7}}};
  plan.stations = {station(StationKind::Dock, "Dock-1", 2, 5), station(StationKind::Dock, "Dock-2", 18, 7)};
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  ASSERT_EQ(result.graph.nodes().size(), 2u);
  ASSERT_EQ(result.graph.arcs().size(), 1u);
  const LaneArc& arc = result.graph.arcs()[0];
  EXPECT_EQ(arc.points.size(), 4u);  // the drawn geometry, joint included
  EXPECT_NEAR(arc.length, 8.0 + std::hypot(4.0, 2.0) + 4.0, 0.05);
  expectSoundArcs(result, params);
}

TEST(LaneBuilder, ExplicitLaneWithoutClearanceThrowsNamingIt)
{
  Floorplan plan;
  plan.source = "tight.mif";
  plan.rooms = {rectangle(0, 0, 20, 10)};
  plan.obstacles = {rectangle(9, 4, 11, 6)};
  plan.lanes = {{{1, 2}, {19, 2}}, {{1, 5.2}, {19, 5.2}}};  // lane 1 runs through the obstacle
  try
  {
    buildLaneGraph(plan, GraphParams());
    FAIL() << "no GraphBuildError";
  }
  catch (const GraphBuildError& error)
  {
    EXPECT_EQ(error.subject(), "lane 1");
    EXPECT_NE(std::string(error.what()).find("tight.mif: lane 1 violates the clearance"), std::string::npos)
      << error.what();
  }
}

TEST(LaneBuilder, CapacityFormula)
{
  GraphParams params;  // 0.762 + 0.5 = 1.262 m per vehicle
  EXPECT_EQ(arcCapacity(0.0, params), 1u);
  EXPECT_EQ(arcCapacity(0.3, params), 1u);
  EXPECT_EQ(arcCapacity(1.261, params), 1u);
  EXPECT_EQ(arcCapacity(2.6, params), 2u);
  EXPECT_EQ(arcCapacity(12.62, params), 10u);
  EXPECT_EQ(arcCapacity(12.61, params), 9u);
  params.vehicle_gap = 0.0;
  EXPECT_EQ(arcCapacity(7.62, params), 10u);
  EXPECT_EQ(arcCapacity(std::numeric_limits<double>::quiet_NaN(), params), 1u);
}

TEST(LaneBuilder, InvalidParametersThrow)
{
  GraphParams params;
  params.resolution = 1.0;
  try
  {
    buildLaneGraph(rackHall(), params);
    FAIL() << "no GraphBuildError";
  }
  catch (const GraphBuildError& error)
  {
    EXPECT_NE(std::string(error.what()).find("racks.mif: parameters are invalid: resolution:"), std::string::npos)
      << error.what();
  }
  Floorplan no_room;
  EXPECT_THROW(buildLaneGraph(no_room, GraphParams()), GraphBuildError);
}

TEST(LaneBuilder, LargeMapsAreCoarsenedWithAWarning)
{
  GraphParams params;
  params.max_grid_cells = 100000;  // the rack hall needs 240 000 cells at 5 cm
  const Floorplan plan = rackHall();
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  EXPECT_GT(result.resolution, params.resolution);
  EXPECT_LE(result.grid.cells(), params.max_grid_cells);
  ASSERT_FALSE(result.warnings.empty());
  EXPECT_NE(result.warnings[0].find("resolution coarsened"), std::string::npos);
  EXPECT_EQ(result.components, 1);
  expectStationsAttached(result.graph, plan);
  GraphParams at_result = params;
  at_result.resolution = result.resolution;
  expectSoundArcs(result, at_result);

  params.max_grid_cells = 1000;  // would need cells coarser than half the clearance
  EXPECT_THROW(buildLaneGraph(plan, params), GraphBuildError);
}

TEST(LaneBuilder, AHugeRoomIsAnErrorNotAHang)
{
  // Issue 13, finding 3: a Room corner of 1e300 made the choice of resolution loop for ever
  // (1e296 + 0.001 == 1e296). The reader refuses such a Room; the builder ends on its own too.
  Floorplan plan = rackHall();
  plan.rooms = {rectangle(0, 0, 1e300, 20)};
  try
  {
    buildLaneGraph(plan, GraphParams());
    FAIL() << "a 1e300 m room was accepted";
  }
  catch (const GraphBuildError& e)
  {
    EXPECT_NE(std::string(e.what()).find("racks.mif"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is too large"), std::string::npos) << e.what();
  }
  plan.rooms = {rectangle(0, 0, 1e6, 20)};
  EXPECT_THROW(buildLaneGraph(plan, GraphParams()), GraphBuildError);
}

TEST(LaneBuilder, DeadEndsAreKeptWhenAskedTo)
{
  Floorplan plan;
  plan.source = "t.mif";
  plan.rooms = {rectangle(0, 0, 20, 2.4), rectangle(8.8, 2.4, 11.2, 10)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.7, 1.2), station(StationKind::Dock, "Dock-2", 19.3, 1.2)};
  GraphParams params;
  EXPECT_TRUE(intersectionsOfDegree(buildLaneGraph(plan, params), 3).empty());  // the branch leads nowhere
  params.prune_dead_ends = false;
  EXPECT_EQ(intersectionsOfDegree(buildLaneGraph(plan, params), 3).size(), 1u);
}

/// A plus sign of bars `arm` long and `thick` wide, centred in a size x size image.
std::vector<std::uint8_t> plusImage(int size, int arm, int thick)
{
  std::vector<std::uint8_t> image(size * size, 0);
  const int c = size / 2;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      if ((std::abs(i - c) <= arm && std::abs(j - c) <= thick / 2) ||
          (std::abs(j - c) <= arm && std::abs(i - c) <= thick / 2))
        image[j * size + i] = 1;
  return image;
}

TEST(Skeleton, ThinsToOnePixelAndTracesOneJunction)
{
  const int size = 61;
  const std::vector<std::uint8_t> skeleton = thinSkeleton(plusImage(size, 25, 9), size, size);
  // One pixel wide: no 2 x 2 block of skeleton pixels.
  for (int j = 0; j + 1 < size; ++j)
    for (int i = 0; i + 1 < size; ++i)
      EXPECT_FALSE(skeleton[j * size + i] && skeleton[j * size + i + 1] && skeleton[(j + 1) * size + i] &&
                   skeleton[(j + 1) * size + i + 1]);
  const std::vector<float> priority(size * size, 0.0f);
  const SkeletonGraph graph = traceSkeleton(skeleton, size, size, priority);
  std::size_t junctions = 0;
  std::size_t ends = 0;
  for (std::size_t n = 0; n < graph.nodes.size(); ++n)
  {
    std::size_t incident = 0;
    for (const SkeletonGraph::Edge& edge : graph.edges)
      incident += (edge.from == static_cast<int>(n)) + (edge.to == static_cast<int>(n));
    junctions += incident >= 3;
    ends += incident == 1;
  }
  EXPECT_EQ(junctions, 1u);
  EXPECT_GE(ends, 4u);  // the four arms (Zhang-Suen may fork at the square ends)
  // Every chain is 8-connected.
  for (const SkeletonGraph::Edge& edge : graph.edges)
    for (std::size_t k = 1; k < edge.pixels.size(); ++k)
    {
      const int a = edge.pixels[k - 1];
      const int b = edge.pixels[k];
      EXPECT_LE(std::abs(a % size - b % size), 1);
      EXPECT_LE(std::abs(a / size - b / size), 1);
    }
}

TEST(Skeleton, RingWithoutJunctionBecomesALoop)
{
  // An annulus: its skeleton is a circle without any junction or end.
  const int size = 60;
  std::vector<std::uint8_t> image(size * size, 0);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
    {
      const double r = std::hypot(i - 29.5, j - 29.5);
      image[j * size + i] = r >= 15.0 && r <= 24.0;
    }
  const std::vector<std::uint8_t> skeleton = thinSkeleton(image, size, size);
  const SkeletonGraph graph = traceSkeleton(skeleton, size, size, std::vector<float>(size * size, 0.0f));
  ASSERT_EQ(graph.nodes.size(), 1u);
  ASSERT_EQ(graph.edges.size(), 1u);
  EXPECT_EQ(graph.edges[0].from, graph.edges[0].to);
  std::size_t skeleton_pixels = 0;
  for (std::uint8_t pixel : skeleton)
    skeleton_pixels += pixel;
  EXPECT_EQ(graph.edges[0].pixels.size(), skeleton_pixels + 1);  // round and back to the node
  EXPECT_GT(skeleton_pixels, 80u);
}

TEST(GraphParams, ValidateAcceptsDefaultsAndRejectsBadValues)
{
  EXPECT_EQ(GraphParams().validate(), "");
  auto problem = [](auto change)
  {
    GraphParams params;
    change(params);
    return params.validate();
  };
  auto field = [](const std::string& message) { return message.substr(0, message.find(':')); };
  EXPECT_EQ(field(problem([](GraphParams& p) { p.vehicle_length = 0; })), "vehicle_length");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.vehicle_width = -1; })), "vehicle_width");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.vehicle_width = std::nan(""); })), "vehicle_width");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.safety_margin = -0.1; })), "safety_margin");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.motion.speed = 0; })), "vehicle_speed");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.motion.yaw_rate = -1; })), "vehicle_yaw_rate");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.motion.turn_threshold = 4.0; })), "vehicle_turn_threshold");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.motion.lift_up_s = -1; })), "lift_up_s");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.motion.lift_down_s = std::nan(""); })), "lift_down_s");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.resolution = 0; })), "resolution");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.resolution = 0.25; })), "resolution");  // > clearance / 2
  EXPECT_EQ(field(problem([](GraphParams& p) { p.vehicle_gap = -1; })), "vehicle_gap");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.min_spur_length = -1; })), "min_spur_length");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.simplify_tolerance = -0.01; })), "simplify_tolerance");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.simplify_tolerance = 1.0; })), "simplify_tolerance");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.two_lane_min_width = 1.7; })), "two_lane_min_width");  // < 1.87
  EXPECT_EQ(field(problem([](GraphParams& p) { p.two_lane_min_width = -1.0; })), "two_lane_min_width");
  EXPECT_EQ(problem([](GraphParams& p) { p.two_lane_min_width = 3.0; }), "");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.node_merge_distance = -1; })), "node_merge_distance");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.lane_snap_tolerance = std::numeric_limits<double>::infinity(); })),
            "lane_snap_tolerance");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.station_on_lane_distance = 2.0; })), "station_on_lane_distance");
  EXPECT_EQ(field(problem([](GraphParams& p) { p.max_grid_cells = 0; })), "max_grid_cells");
  EXPECT_EQ(problem([](GraphParams& p) { p.resolution = 0.2; }), "");  // exactly clearance / 2 is fine
}

}  // namespace
}  // namespace map_processing
