#include "map_processing/two_lane_aisles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "graph_checks.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
/// A loop of aisles `aisle` m wide round one rack block, with a loading station and a truck in
/// alcoves off the middle of the long sides and a dock in one off the west side.
Floorplan loopHall(double aisle)
{
  Floorplan plan;
  plan.source = "loop.mif";
  const double w = 24.0, h = 12.0;
  plan.rooms = {rectangle(0, 0, w, h), rectangle(11.4, -1.2, 12.6, 0.0), rectangle(11.4, h, 12.6, h + 1.2),
                rectangle(-1.2, 5.4, 0.0, 6.6)};
  plan.obstacles = {rectangle(aisle, aisle, w - aisle, h - aisle)};
  plan.stations = {station(StationKind::Loading, "Loading-A", 0.5 * w, -0.7),
                   station(StationKind::Unloading, "Truck-1", 0.5 * w, h + 0.7),
                   station(StationKind::Dock, "Dock-1", -0.7, 0.5 * h)};
  return plan;
}

/// Where the arcs cross the vertical line x = x0 below y = below (a horizontal aisle's lanes): arc and y.
std::vector<std::pair<const LaneArc*, double>> crossingsAt(const LaneGraph& graph, double x0, double below)
{
  std::vector<std::pair<const LaneArc*, double>> found;
  for (const LaneArc& arc : graph.arcs())
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const Point2 a = arc.points[k - 1], b = arc.points[k];
      if ((a.x - x0) * (b.x - x0) > 0.0 || a.x == b.x)
        continue;
      const double y = a.y + (x0 - a.x) / (b.x - a.x) * (b.y - a.y);
      if (y < below)
        found.emplace_back(&arc, y);
    }
  return found;
}

TEST(OffsetPolyline, ShiftsStraightLinesAndMitresCorners)
{
  const Polyline straight = offsetPolyline({{0, 0}, {10, 0}}, 0.5);
  ASSERT_EQ(straight.size(), 2u);
  EXPECT_NEAR(straight[0].y, 0.5, 1e-12);  // left of an eastward line is north
  EXPECT_NEAR(straight[1].x, 10.0, 1e-12);
  // An L turning left: the left side is the inner one, its corner pulled in by the offset both ways.
  const Polyline corner = offsetPolyline({{0, 0}, {10, 0}, {10, 10}}, 0.5);
  ASSERT_EQ(corner.size(), 3u);
  EXPECT_NEAR(corner[1].x, 9.5, 1e-12);
  EXPECT_NEAR(corner[1].y, 0.5, 1e-12);
  const Polyline outer = offsetPolyline({{0, 0}, {10, 0}, {10, 10}}, -0.5);
  EXPECT_NEAR(outer[1].x, 10.5, 1e-12);
  EXPECT_NEAR(outer[1].y, -0.5, 1e-12);
}

TEST(OffsetPolyline, RefusesHairpinsAndSegmentsThatWouldReverse)
{
  EXPECT_TRUE(offsetPolyline({{0, 0}, {10, 0}, {0, 0.1}}, 0.5).empty());  // turns back by > 90 degrees
  // A U of two right angles 0.2 m apart: on its inner side the short segment would run backwards, and
  // cutting it leaves a hairpin.
  EXPECT_TRUE(offsetPolyline({{0, 0}, {5, 0}, {5, 0.2}, {0, 0.2}}, 0.5).empty());
  EXPECT_EQ(offsetPolyline({{0, 0}, {5, 0}, {5, 0.2}, {0, 0.2}}, -0.5).size(), 4u);
  EXPECT_TRUE(offsetPolyline({{1, 1}, {1, 1}}, 0.5).empty());
  // A rounded corner of radius 0.3 shifted 0.5 inwards: cut to one mitred corner.
  const Polyline rounded = offsetPolyline({{0, 0}, {9.7, 0}, {9.91, 0.09}, {10, 0.3}, {10, 10}}, 0.5);
  ASSERT_GE(rounded.size(), 3u);
  for (std::size_t k = 1; k < rounded.size(); ++k)
    EXPECT_GT(distance(rounded[k], rounded[k - 1]), 0.0);
  EXPECT_NEAR(rounded.back().x, 9.5, 1e-12);
  EXPECT_NEAR(rounded.front().y, 0.5, 1e-12);
  EXPECT_EQ(offsetPolyline({{0, 0}, {0, 0}, {10, 0}}, 0.5).size(), 2u);  // repeated points are one
}

TEST(TwoLaneAisles, WideAislesGetTwoOneWayLanesRightHandTraffic)
{
  const Floorplan plan = loopHall(2.2);
  const GraphParams params;
  const LaneBuildResult result = buildLaneGraphWithGrid(plan, params);
  expectSoundArcs(result, params);
  // The south aisle, centred on y = 1.1: two lanes pass x = 6, one each way.
  const auto south = crossingsAt(result.graph, 6.0, 3.0);
  ASSERT_EQ(south.size(), 2u);
  for (const auto& [arc, y] : south)
  {
    EXPECT_TRUE(arc->oneway) << "arc " << arc->id;
    // Travelling east there: the arc's points run towards larger x around x = 6.
    std::size_t k = 1;
    while (k + 1 < arc->points.size() && (arc->points[k].x < 6.0) == (arc->points[k - 1].x < 6.0))
      ++k;
    const bool east = arc->points[k].x > arc->points[k - 1].x;
    const double offset = y - 1.1;
    // Right-hand traffic: eastbound to the south of the centre line, westbound to the north.
    EXPECT_EQ(east, offset < 0.0) << "arc " << arc->id;
    // From y = 1.1 give or take how far the skeleton lane is off the aisle's centre (a few centimetres).
    EXPECT_GE(std::fabs(offset), 0.5 * params.laneSeparation() - 0.06) << "arc " << arc->id;
    EXPECT_LE(std::fabs(offset), 0.5 * params.defaultLaneSeparation() + 0.06) << "arc " << arc->id;
  }
  EXPECT_NE(south[0].first->from, south[1].first->from);
  // Stations stay leaves on two-way spurs: a vehicle turns back there.
  for (const char* name : {"Loading-A", "Truck-1", "Dock-1"})
  {
    const NodeId n = result.graph.findStation(name);
    ASSERT_EQ(result.graph.outArcs(n).size(), 1u) << name;
    EXPECT_FALSE(result.graph.arc(result.graph.outArcs(n).front()).oneway) << name;
  }
  // Every station still reaches every other.
  for (const NodeId a : {0u, 1u, 2u})
    for (const NodeId b : {0u, 1u, 2u})
      EXPECT_TRUE(std::isfinite(result.graph.shortestPath(a, b).length)) << a << " -> " << b;
}

TEST(TwoLaneAisles, NarrowAislesAndTheSingleLaneParameterKeepOneTwoWayLane)
{
  GraphParams params;
  // 1.8 m: room for one vehicle with margins, not for two side by side (1.87 m by default).
  const LaneBuildResult narrow = buildLaneGraphWithGrid(loopHall(1.8), params);
  expectSoundArcs(narrow, params);
  for (const LaneArc& arc : narrow.graph.arcs())
    EXPECT_FALSE(arc.oneway) << "arc " << arc.id;
  params.two_lane_aisles = false;
  const LaneBuildResult single = buildLaneGraphWithGrid(loopHall(2.2), params);
  for (const LaneArc& arc : single.graph.arcs())
    EXPECT_FALSE(arc.oneway) << "arc " << arc.id;
  EXPECT_EQ(laneCount(single.graph), laneCount(buildLaneGraphWithGrid(loopHall(2.2), GraphParams()).graph));
}

TEST(TwoLaneAisles, AWiderMinimumWidthKeepsTheseAislesSingle)
{
  GraphParams params;
  params.two_lane_min_width = 2.5;
  const LaneBuildResult result = buildLaneGraphWithGrid(loopHall(2.2), params);
  for (const LaneArc& arc : result.graph.arcs())
    EXPECT_FALSE(arc.oneway) << "arc " << arc.id;
  const LaneBuildResult wide = buildLaneGraphWithGrid(loopHall(3.0), params);
  expectSoundArcs(wide, params);
  const auto south = crossingsAt(wide.graph, 6.0, 4.0);
  ASSERT_EQ(south.size(), 2u);
  EXPECT_TRUE(south[0].first->oneway);
  EXPECT_TRUE(south[1].first->oneway);
}

TEST(TwoLaneAisles, TheTwoLanesMeetAtTheJunctionsSoEveryTurnStaysPossible)
{
  // From Loading-A a vehicle can go either way round the loop, and come back the way it went.
  const LaneBuildResult result = buildLaneGraphWithGrid(loopHall(2.2), GraphParams());
  const LaneGraph& graph = result.graph;
  const NodeId loading = graph.findStation("Loading-A"), truck = graph.findStation("Truck-1");
  const std::vector<GraphPath> there = graph.kShortestPaths(loading, truck, 2);
  ASSERT_EQ(there.size(), 2u);
  // Round either side of the block, on the inner lanes of two corners one way and the outer ones the other:
  // 4 x the lanes' offset longer per corner at most.
  const double corners = 2 * 4 * 0.5 * GraphParams().defaultLaneSeparation();
  EXPECT_NEAR(there[0].length, there[1].length, corners);
  const GraphPath back = graph.shortestPath(truck, loading);
  EXPECT_NEAR(back.length, there[0].length, corners);
  // And the two directions use different arcs on the aisles.
  for (ArcId a : back.arcs)
    if (graph.arc(a).oneway)
    {
      EXPECT_EQ(std::count(there[0].arcs.begin(), there[0].arcs.end(), a), 0) << "arc " << a;
    }
}

}  // namespace
}  // namespace map_processing
