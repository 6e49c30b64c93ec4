#pragma once
// Checks shared by the lane-graph tests: what every built graph must satisfy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "map_processing/floorplan.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
inline Polygon rectangle(double x0, double y0, double x1, double y1)
{
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline Station station(StationKind kind, const std::string& name, double x, double y)
{
  Station s;
  s.kind = kind;
  s.name = name;
  s.position = {x, y};
  if (kind == StationKind::Loading)
    s.pallet_type = name.substr(name.rfind('-') + 1);
  return s;
}

inline std::size_t degree(const LaneGraph& graph, NodeId n)
{
  std::size_t d = 0;
  for (const LaneArc& arc : graph.arcs())
    d += (arc.from == n) + (arc.to == n);
  return d;
}

inline std::vector<NodeId> intersectionsOfDegree(const LaneGraph& graph, std::size_t at_least)
{
  std::vector<NodeId> found;
  for (const LaneNode& node : graph.nodes())
    if (node.kind == NodeKind::Intersection && degree(graph, node.id) >= at_least)
      found.push_back(node.id);
  return found;
}

/// Arcs meet only at nodes: a crossing without a node would be a conflict the supervisor cannot see.
inline void expectNoCrossings(const LaneGraph& graph)
{
  const std::vector<LaneArc>& arcs = graph.arcs();
  for (std::size_t x = 0; x < arcs.size(); ++x)
    for (std::size_t y = x + 1; y < arcs.size(); ++y)
      for (std::size_t i = 1; i < arcs[x].points.size(); ++i)
        for (std::size_t j = 1; j < arcs[y].points.size(); ++j)
        {
          const Point2 a = arcs[x].points[i - 1];
          const Point2 r = arcs[x].points[i] - a;
          const Point2 c = arcs[y].points[j - 1];
          const Point2 q = arcs[y].points[j] - c;
          const double denominator = cross(r, q);
          if (std::fabs(denominator) < 1e-12)
            continue;
          const double t = cross(c - a, q) / denominator;
          const double u = cross(c - a, r) / denominator;
          EXPECT_FALSE(t > 1e-6 && t < 1 - 1e-6 && u > 1e-6 && u < 1 - 1e-6)
            << "arcs " << x << " and " << y << " cross at (" << (a + t * r).x << ", " << (a + t * r).y << ")";
        }
}

/// Lanes as a single-lane network would count them: a wide aisle's two one-way arcs are one lane.
inline std::size_t laneCount(const LaneGraph& graph)
{
  std::size_t lanes = 0;
  for (const LaneArc& arc : graph.arcs())
    lanes += arc.oneway ? 1 : 2;
  return lanes / 2;
}

/// Every point of every arc (sampled every 1 cm) keeps the clearance; arcs run node to node,
/// carry the capacity formula and cross no other arc; a one-way arc has its twin running back
/// between the same nodes (a wide aisle's other direction).
inline void expectSoundArcs(const LaneBuildResult& result, const GraphParams& params)
{
  for (const LaneArc& arc : result.graph.arcs())
  {
    ASSERT_GE(arc.points.size(), 2u);
    EXPECT_NEAR(distance(arc.points.front(), result.graph.node(arc.from).position), 0.0, 1e-9);
    EXPECT_NEAR(distance(arc.points.back(), result.graph.node(arc.to).position), 0.0, 1e-9);
    EXPECT_NE(arc.from, arc.to);
    if (arc.oneway)
    {
      EXPECT_TRUE(std::any_of(result.graph.arcs().begin(), result.graph.arcs().end(),
                              [&](const LaneArc& twin)
                              { return twin.oneway && twin.from == arc.to && twin.to == arc.from; }))
        << "one-way arc " << arc.id << " has no twin";
    }
    EXPECT_NEAR(arc.length, polylineLength(arc.points), 1e-9);
    EXPECT_EQ(arc.capacity, arcCapacity(arc.length, params));
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const Point2 a = arc.points[k - 1];
      const Point2 b = arc.points[k];
      const int samples = std::max(1, static_cast<int>(std::ceil(distance(a, b) / 0.01)));
      for (int s = 0; s <= samples; ++s)
      {
        const Point2 p = a + (static_cast<double>(s) / samples) * (b - a);
        ASSERT_GE(result.grid.clearanceAt(p), params.clearance() - 1e-6)
          << "arc " << arc.id << " at (" << p.x << ", " << p.y << ")";
      }
    }
  }
  expectNoCrossings(result.graph);
}

/// Stations are all there, in file order by kind, with an arc each.
inline void expectStationsAttached(const LaneGraph& graph, const Floorplan& plan)
{
  for (const Station& s : plan.stations)
  {
    const NodeId n = graph.findStation(s.name);
    ASSERT_NE(n, kNoNode) << s.name;
    EXPECT_GE(degree(graph, n), 1u) << s.name;
    EXPECT_NEAR(distance(graph.node(n).position, s.position), 0.0, 1e-9) << s.name;
    EXPECT_EQ(graph.node(n).pallet_type, s.pallet_type);
  }
}

}  // namespace map_processing
