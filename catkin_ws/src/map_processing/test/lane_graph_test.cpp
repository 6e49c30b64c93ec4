#include "map_processing/lane_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <stdexcept>

#include "map_processing/path_cache.h"

namespace map_processing
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-9;

/// Adds an arc whose polyline has exactly `length` (>= straight distance) so tests can use
/// textbook weights. Between coincident nodes it runs out and back along x, which keeps small
/// binary-fraction lengths exact in floating point (so ties really are ties).
ArcId addArcWithLength(LaneGraph& g, NodeId a, NodeId b, double length, bool oneway = false, std::uint32_t capacity = 1)
{
  const Point2 pa = g.node(a).position;
  const Point2 pb = g.node(b).position;
  const double d = distance(pa, pb);
  if (d == 0.0)
    return g.addArc(a, b, {pa, pa + Point2{length / 2.0, 0.0}, pb}, capacity, oneway);
  const double h = std::sqrt(std::max(0.0, length * length / 4.0 - d * d / 4.0));
  const Point2 mid = 0.5 * (pa + pb);
  const Point2 dir = (1.0 / d) * (pb - pa);
  const Point2 perp{-dir.y, dir.x};
  return g.addArc(a, b, {pa, mid + h * perp, pb}, capacity, oneway);
}

/// Nodes all at the origin, so arc lengths are set freely by addArcWithLength.
std::vector<NodeId> addStackedNodes(LaneGraph& g, int count)
{
  std::vector<NodeId> ids;
  for (int i = 0; i < count; ++i)
    ids.push_back(g.addNode({0.0, 0.0}));
  return ids;
}

/// Checks that a path is a valid, loopless walk from `from` to `to` respecting one-way arcs,
/// with the length equal to the sum of its arcs.
void expectValidSimplePath(const LaneGraph& g, const GraphPath& p, NodeId from, NodeId to)
{
  ASSERT_FALSE(p.empty());
  ASSERT_EQ(p.nodes.size(), p.arcs.size() + 1);
  EXPECT_EQ(p.nodes.front(), from);
  EXPECT_EQ(p.nodes.back(), to);
  double length = 0.0;
  for (std::size_t i = 0; i < p.arcs.size(); ++i)
  {
    const LaneArc& a = g.arc(p.arcs[i]);
    const NodeId u = p.nodes[i];
    const NodeId v = p.nodes[i + 1];
    const bool forward = a.from == u && a.to == v;
    const bool backward = !a.oneway && a.to == u && a.from == v;
    EXPECT_TRUE(forward || backward) << "arc " << a.id << " does not lead " << u << " -> " << v;
    length += a.length;
  }
  EXPECT_NEAR(p.length, length, kTol);
  std::set<NodeId> unique(p.nodes.begin(), p.nodes.end());
  EXPECT_EQ(unique.size(), p.nodes.size()) << "path repeats a node";
}

void expectSortedDistinct(const std::vector<GraphPath>& paths)
{
  std::set<std::vector<ArcId>> seen;
  for (std::size_t i = 0; i < paths.size(); ++i)
  {
    if (i > 0)
    {
      EXPECT_LE(paths[i - 1].length, paths[i].length + kTol);
    }
    EXPECT_TRUE(seen.insert(paths[i].arcs).second) << "duplicate path " << i;
  }
}

/// rows x cols grid, unit spacing, straight two-way arcs.
LaneGraph makeGrid(int rows, int cols)
{
  LaneGraph g;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      g.addNode({static_cast<double>(c), static_cast<double>(r)});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      const NodeId n = static_cast<NodeId>(r * cols + c);
      if (c + 1 < cols)
        g.addArc(n, n + 1, {}, 1, false);
      if (r + 1 < rows)
        g.addArc(n, n + static_cast<NodeId>(cols), {}, 1, false);
    }
  return g;
}

/// The example graph from the Wikipedia article on Yen's algorithm (directed).
struct YenExample
{
  LaneGraph g;
  NodeId c, d, e, f, gg, h;
  YenExample()
  {
    auto n = addStackedNodes(g, 6);
    c = n[0], d = n[1], e = n[2], f = n[3], gg = n[4], h = n[5];
    addArcWithLength(g, c, d, 3, true);
    addArcWithLength(g, c, e, 2, true);
    addArcWithLength(g, d, f, 4, true);
    addArcWithLength(g, e, d, 1, true);
    addArcWithLength(g, e, f, 2, true);
    addArcWithLength(g, e, gg, 3, true);
    addArcWithLength(g, f, gg, 2, true);
    addArcWithLength(g, f, h, 1, true);
    addArcWithLength(g, gg, h, 2, true);
  }
};

// ---------------------------------------------------------------- construction

TEST(LaneGraphBuild, NodeIdsAreDense)
{
  LaneGraph g;
  EXPECT_EQ(g.addNode({0, 0}), 0u);
  EXPECT_EQ(g.addNode({1, 0}, NodeKind::Loading, "L1", "euro"), 1u);
  EXPECT_EQ(g.addNode({2, 0}), 2u);
  ASSERT_EQ(g.nodes().size(), 3u);
  EXPECT_EQ(g.node(1).id, 1u);
  EXPECT_EQ(g.node(1).kind, NodeKind::Loading);
  EXPECT_EQ(g.node(1).name, "L1");
  EXPECT_EQ(g.node(1).pallet_type, "euro");
  EXPECT_DOUBLE_EQ(g.node(2).position.x, 2.0);
}

TEST(LaneGraphBuild, ArcIdsAreDenseAndFieldsStored)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  const NodeId b = g.addNode({3, 4});
  const NodeId c = g.addNode({3, 0});
  EXPECT_EQ(g.addArc(a, b, {}, 2, false), 0u);
  EXPECT_EQ(g.addArc(b, c, {{3, 4}, {3, 0}}, 1, true), 1u);
  const LaneArc& ab = g.arc(0);
  EXPECT_EQ(ab.id, 0u);
  EXPECT_EQ(ab.from, a);
  EXPECT_EQ(ab.to, b);
  EXPECT_DOUBLE_EQ(ab.length, 5.0);
  EXPECT_EQ(ab.capacity, 2u);
  EXPECT_FALSE(ab.oneway);
  EXPECT_TRUE(g.arc(1).oneway);
  EXPECT_EQ(g.arcs().size(), 2u);
}

TEST(LaneGraphBuild, EmptyPointsGiveStraightSegment)
{
  LaneGraph g;
  const NodeId a = g.addNode({1, 1});
  const NodeId b = g.addNode({4, 5});
  const ArcId arc = g.addArc(a, b, {}, 1, false);
  ASSERT_EQ(g.arc(arc).points.size(), 2u);
  EXPECT_DOUBLE_EQ(g.arc(arc).points.front().x, 1.0);
  EXPECT_DOUBLE_EQ(g.arc(arc).points.back().y, 5.0);
  EXPECT_DOUBLE_EQ(g.arc(arc).length, 5.0);
}

TEST(LaneGraphBuild, LengthFollowsPolyline)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  const NodeId b = g.addNode({2, 0});
  const ArcId arc = g.addArc(a, b, {{0, 0}, {0, 1}, {2, 1}, {2, 0}}, 1, false);
  EXPECT_DOUBLE_EQ(g.arc(arc).length, 4.0);
}

TEST(LaneGraphBuild, EndpointToleranceAccepted)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  const NodeId b = g.addNode({1, 0});
  EXPECT_NO_THROW(g.addArc(a, b, {{5e-7, 0}, {1, -5e-7}}, 1, false));
}

TEST(LaneGraphBuild, InvalidArcsThrow)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  const NodeId b = g.addNode({1, 0});
  EXPECT_THROW(g.addArc(a, 7, {}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(9, b, {}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(kNoNode, b, {}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(a, a, {}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(a, b, {}, 0, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(a, b, {{0, 0}}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(a, b, {{0.1, 0}, {1, 0}}, 1, false), std::invalid_argument);
  EXPECT_THROW(g.addArc(a, b, {{0, 0}, {1, 1e-5}}, 1, false), std::invalid_argument);
  // Reversed geometry: points must run from `from` to `to`.
  EXPECT_THROW(g.addArc(a, b, {{1, 0}, {0, 0}}, 1, false), std::invalid_argument);
  EXPECT_TRUE(g.arcs().empty()) << "failed addArc must not leave an arc behind";
  EXPECT_TRUE(g.outArcs(a).empty());
  EXPECT_TRUE(g.outArcs(b).empty());
}

TEST(LaneGraphBuild, InvalidArcMessageIsInformative)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  try
  {
    g.addArc(a, a, {}, 1, false);
    FAIL() << "expected invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("itself"), std::string::npos) << e.what();
  }
}

TEST(LaneGraphBuild, OutArcsAndOtherEnd)
{
  LaneGraph g;
  const NodeId a = g.addNode({0, 0});
  const NodeId b = g.addNode({1, 0});
  const NodeId c = g.addNode({2, 0});
  const ArcId ab = g.addArc(a, b, {}, 1, false);
  const ArcId bc = g.addArc(b, c, {}, 1, true);
  EXPECT_EQ(g.outArcs(a), std::vector<ArcId>({ab}));
  EXPECT_EQ(g.outArcs(b), std::vector<ArcId>({ab, bc}));
  EXPECT_TRUE(g.outArcs(c).empty());
  EXPECT_EQ(g.otherEnd(ab, a), b);
  EXPECT_EQ(g.otherEnd(ab, b), a);
  EXPECT_EQ(g.otherEnd(bc, b), c);
  EXPECT_THROW(g.otherEnd(ab, c), std::invalid_argument);
  EXPECT_THROW(g.otherEnd(42, a), std::out_of_range);
  EXPECT_THROW(g.outArcs(5), std::out_of_range);
}

// ---------------------------------------------------------------- stations, components

TEST(LaneGraphStations, FindStationIsExactAndCaseSensitive)
{
  LaneGraph g;
  g.addNode({0, 0});
  const NodeId l = g.addNode({1, 0}, NodeKind::Loading, "Load_A", "euro");
  const NodeId u = g.addNode({2, 0}, NodeKind::Unloading, "Unload_A");
  EXPECT_EQ(g.findStation("Load_A"), l);
  EXPECT_EQ(g.findStation("Unload_A"), u);
  EXPECT_EQ(g.findStation("load_a"), kNoNode);
  EXPECT_EQ(g.findStation("Load"), kNoNode);
  EXPECT_EQ(g.findStation("Load_A "), kNoNode);
  EXPECT_EQ(g.findStation(""), kNoNode) << "intersections have empty names and are not stations";
}

TEST(LaneGraphStations, StationsByKindInIdOrder)
{
  LaneGraph g;
  const NodeId d1 = g.addNode({0, 0}, NodeKind::Dock, "D1");
  const NodeId l1 = g.addNode({1, 0}, NodeKind::Loading, "L1");
  g.addNode({2, 0});
  const NodeId l2 = g.addNode({3, 0}, NodeKind::Loading, "L2");
  const NodeId d2 = g.addNode({4, 0}, NodeKind::Dock, "D2");
  EXPECT_EQ(g.stations(NodeKind::Loading), std::vector<NodeId>({l1, l2}));
  EXPECT_EQ(g.stations(NodeKind::Dock), std::vector<NodeId>({d1, d2}));
  EXPECT_TRUE(g.stations(NodeKind::Unloading).empty());
  EXPECT_EQ(g.stations(NodeKind::Intersection), std::vector<NodeId>({2}));
}

TEST(LaneGraphComponents, EmptyGraphHasNone)
{
  LaneGraph g;
  EXPECT_EQ(g.components(), 0);
}

TEST(LaneGraphComponents, IsolatedNodesCount)
{
  LaneGraph g;
  g.addNode({0, 0});
  g.addNode({1, 0});
  g.addNode({2, 0});
  EXPECT_EQ(g.components(), 3);
  g.addArc(0, 1, {}, 1, true);
  EXPECT_EQ(g.components(), 2);
  g.addArc(2, 1, {}, 1, true);
  EXPECT_EQ(g.components(), 1) << "one-way arcs connect for component purposes";
}

TEST(LaneGraphComponents, DisconnectedPieces)
{
  LaneGraph g = makeGrid(2, 2);
  const NodeId a = g.addNode({10, 10});
  const NodeId b = g.addNode({11, 10});
  g.addArc(a, b, {}, 1, false);
  g.addArc(a, b, {}, 1, false);  // parallel
  g.addNode({20, 20});
  EXPECT_EQ(g.components(), 3);
}

// ---------------------------------------------------------------- shortest paths

TEST(LaneGraphShortest, LineGraph)
{
  LaneGraph g;
  for (int i = 0; i < 5; ++i)
    g.addNode({static_cast<double>(i), 0});
  for (NodeId i = 0; i + 1 < 5; ++i)
    g.addArc(i, i + 1, {}, 1, false);
  const GraphPath p = g.shortestPath(0, 4);
  expectValidSimplePath(g, p, 0, 4);
  EXPECT_EQ(p.nodes, std::vector<NodeId>({0, 1, 2, 3, 4}));
  EXPECT_EQ(p.arcs, std::vector<ArcId>({0, 1, 2, 3}));
  EXPECT_NEAR(p.length, 4.0, kTol);
  const GraphPath back = g.shortestPath(4, 1);
  EXPECT_EQ(back.nodes, std::vector<NodeId>({4, 3, 2, 1}));
  EXPECT_NEAR(back.length, 3.0, kTol);
}

TEST(LaneGraphShortest, FromEqualsTo)
{
  LaneGraph g = makeGrid(2, 2);
  const GraphPath p = g.shortestPath(3, 3);
  EXPECT_FALSE(p.empty());
  EXPECT_EQ(p.nodes, std::vector<NodeId>({3}));
  EXPECT_TRUE(p.arcs.empty());
  EXPECT_DOUBLE_EQ(p.length, 0.0);

  LaneGraph lone;
  lone.addNode({0, 0});
  EXPECT_EQ(lone.shortestPath(0, 0).nodes, std::vector<NodeId>({0}));
}

TEST(LaneGraphShortest, Unreachable)
{
  LaneGraph g;
  g.addNode({0, 0});
  g.addNode({1, 0});
  g.addNode({5, 5});
  g.addArc(0, 1, {}, 1, false);
  const GraphPath p = g.shortestPath(0, 2);
  EXPECT_TRUE(p.empty());
  EXPECT_TRUE(p.arcs.empty());
  EXPECT_EQ(p.length, kInf);
}

TEST(LaneGraphShortest, OneWayRespected)
{
  LaneGraph g;
  g.addNode({0, 0});
  g.addNode({1, 0});
  g.addArc(0, 1, {}, 1, true);
  EXPECT_NEAR(g.shortestPath(0, 1).length, 1.0, kTol);
  EXPECT_TRUE(g.shortestPath(1, 0).empty());
}

TEST(LaneGraphShortest, OneWayLoopGoesAround)
{
  LaneGraph g;
  auto n = addStackedNodes(g, 6);
  for (int i = 0; i < 6; ++i)
    addArcWithLength(g, n[i], n[(i + 1) % 6], 1.0, true);
  const GraphPath p = g.shortestPath(n[1], n[0]);
  expectValidSimplePath(g, p, n[1], n[0]);
  EXPECT_EQ(p.nodes, std::vector<NodeId>({1, 2, 3, 4, 5, 0}));
  EXPECT_NEAR(p.length, 5.0, 1e-9);
  const auto all = g.kShortestPaths(n[1], n[0], 4);
  ASSERT_EQ(all.size(), 1u);
}

TEST(LaneGraphShortest, OneWayShortcutUsedOnlyForward)
{
  // Two-way long way round plus a one-way shortcut 0 -> 2.
  LaneGraph g;
  auto n = addStackedNodes(g, 3);
  addArcWithLength(g, n[0], n[1], 1.0);
  addArcWithLength(g, n[1], n[2], 1.0);
  const ArcId shortcut = addArcWithLength(g, n[0], n[2], 0.5, true);
  const GraphPath fwd = g.shortestPath(n[0], n[2]);
  EXPECT_EQ(fwd.arcs, std::vector<ArcId>({shortcut}));
  const GraphPath rev = g.shortestPath(n[2], n[0]);
  EXPECT_EQ(rev.nodes, std::vector<NodeId>({2, 1, 0}));
  EXPECT_NEAR(rev.length, 2.0, 1e-9);
}

TEST(LaneGraphShortest, GridCornerToCorner)
{
  LaneGraph g = makeGrid(4, 5);
  const GraphPath p = g.shortestPath(0, 19);
  expectValidSimplePath(g, p, 0, 19);
  EXPECT_NEAR(p.length, 7.0, kTol);
  EXPECT_EQ(p.arcs.size(), 7u);
}

TEST(LaneGraphShortest, ParallelArcsPickShorter)
{
  LaneGraph g;
  auto n = addStackedNodes(g, 2);
  const ArcId slow = addArcWithLength(g, n[0], n[1], 3.0);
  const ArcId fast = addArcWithLength(g, n[0], n[1], 1.0);
  EXPECT_EQ(g.shortestPath(n[0], n[1]).arcs, std::vector<ArcId>({fast}));
  EXPECT_EQ(g.shortestPath(n[1], n[0]).arcs, std::vector<ArcId>({fast}));
  const auto paths = g.kShortestPaths(n[0], n[1], 5);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].arcs, std::vector<ArcId>({fast}));
  EXPECT_EQ(paths[1].arcs, std::vector<ArcId>({slow}));
  EXPECT_NEAR(paths[1].length, 3.0, 1e-9);
}

TEST(LaneGraphShortest, ParallelArcsTieBreakDeterministic)
{
  LaneGraph g;
  g.addNode({0, 0});
  g.addNode({1, 0});
  g.addArc(0, 1, {}, 1, false);
  g.addArc(0, 1, {}, 1, false);
  EXPECT_EQ(g.shortestPath(0, 1).arcs, std::vector<ArcId>({0}));
  const auto paths = g.kShortestPaths(0, 1, 3);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].arcs, std::vector<ArcId>({0}));
  EXPECT_EQ(paths[1].arcs, std::vector<ArcId>({1}));
  EXPECT_EQ(paths[0].nodes, paths[1].nodes);
}

TEST(LaneGraphShortest, ParallelOneWayOppositeDirections)
{
  LaneGraph g;
  g.addNode({0, 0});
  g.addNode({1, 0});
  const ArcId there = g.addArc(0, 1, {}, 1, true);
  const ArcId back = g.addArc(1, 0, {}, 1, true);
  EXPECT_EQ(g.shortestPath(0, 1).arcs, std::vector<ArcId>({there}));
  EXPECT_EQ(g.shortestPath(1, 0).arcs, std::vector<ArcId>({back}));
  EXPECT_EQ(g.kShortestPaths(0, 1, 3).size(), 1u);
}

TEST(LaneGraphShortest, InvalidNodesThrow)
{
  LaneGraph g = makeGrid(2, 2);
  EXPECT_THROW(g.shortestPath(0, 9), std::out_of_range);
  EXPECT_THROW(g.kShortestPaths(9, 0, 2), std::out_of_range);
  EXPECT_THROW(g.distancesFrom(kNoNode), std::out_of_range);
}

TEST(LaneGraphShortest, AvoidingNodesAndArcsGoesRoundThem)
{
  // A 3 x 3 grid: from corner 0 to corner 8 round the centre (4) and, with arc 0-1 closed too, by the other side.
  LaneGraph g = makeGrid(3, 3);
  std::vector<char> nodes(g.nodes().size(), 0);
  std::vector<char> arcs(g.arcs().size(), 0);
  nodes[4] = 1;
  const GraphPath round = g.shortestPathAvoiding(0, 8, nodes, arcs);
  expectValidSimplePath(g, round, 0, 8);
  EXPECT_EQ(std::count(round.nodes.begin(), round.nodes.end(), 4), 0);
  EXPECT_NEAR(round.length, g.shortestPath(0, 8).length, kTol);  // as short: the grid's border
  for (ArcId a : g.outArcs(0))
    if (g.otherEnd(a, 0) == 1)
      arcs[a] = 1;
  const GraphPath other = g.shortestPathAvoiding(0, 8, nodes, arcs);
  expectValidSimplePath(g, other, 0, 8);
  EXPECT_EQ(other.nodes[1], 3u);
  // The start may itself be marked (a vehicle leaving what it holds); the goal may not be entered.
  nodes[0] = 1;
  EXPECT_FALSE(g.shortestPathAvoiding(0, 8, nodes, arcs).empty());
  nodes[8] = 1;
  EXPECT_TRUE(g.shortestPathAvoiding(0, 8, nodes, arcs).empty());
  EXPECT_THROW(g.shortestPathAvoiding(0, 8, std::vector<char>(2, 0), arcs), std::invalid_argument);
  EXPECT_THROW(g.shortestPathAvoiding(0, 99, nodes, arcs), std::out_of_range);
}

TEST(LaneGraphShortest, ClosedCopyKeepsIdsAndLeadsRound)
{
  LaneGraph g = makeGrid(3, 3);
  const LaneGraph closed = g.closed({4}, {});
  ASSERT_EQ(closed.nodes().size(), g.nodes().size());
  ASSERT_EQ(closed.arcs().size(), g.arcs().size());
  EXPECT_TRUE(closed.outArcs(4).empty());
  EXPECT_TRUE(closed.shortestPath(0, 4).empty());
  const GraphPath round = closed.shortestPath(1, 7);
  expectValidSimplePath(g, round, 1, 7);
  EXPECT_EQ(std::count(round.nodes.begin(), round.nodes.end(), 4), 0);
  EXPECT_GT(round.length, g.shortestPath(1, 7).length);
  // Closing the arcs out of a corner cuts it off; unknown ids are ignored.
  std::vector<ArcId> corner(g.outArcs(0).begin(), g.outArcs(0).end());
  corner.push_back(12345);
  const LaneGraph cut = g.closed({999}, corner);
  EXPECT_EQ(cut.distancesFrom(8)[0], kInf);
  EXPECT_FALSE(cut.shortestPath(8, 1).empty());
}

TEST(LaneGraphDistances, MatchShortestPaths)
{
  LaneGraph g = makeGrid(3, 4);
  g.addNode({50, 50});
  const auto dist = g.distancesFrom(5);
  ASSERT_EQ(dist.size(), g.nodes().size());
  EXPECT_DOUBLE_EQ(dist[5], 0.0);
  for (NodeId n = 0; n < 12; ++n)
    EXPECT_NEAR(dist[n], g.shortestPath(5, n).length, kTol);
  EXPECT_EQ(dist[12], kInf);
}

TEST(LaneGraphDistances, RespectOneWay)
{
  LaneGraph g;
  auto n = addStackedNodes(g, 4);
  for (int i = 0; i < 4; ++i)
    addArcWithLength(g, n[i], n[(i + 1) % 4], 1.0, true);
  const auto d = g.distancesFrom(n[0]);
  EXPECT_NEAR(d[1], 1.0, 1e-9);
  EXPECT_NEAR(d[2], 2.0, 1e-9);
  EXPECT_NEAR(d[3], 3.0, 1e-9);
}

// ---------------------------------------------------------------- Yen

TEST(LaneGraphYen, WikipediaExample)
{
  YenExample ex;
  const auto paths = ex.g.kShortestPaths(ex.c, ex.h, 3);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0].nodes, std::vector<NodeId>({ex.c, ex.e, ex.f, ex.h}));
  EXPECT_NEAR(paths[0].length, 5.0, 1e-9);
  EXPECT_EQ(paths[1].nodes, std::vector<NodeId>({ex.c, ex.e, ex.gg, ex.h}));
  EXPECT_NEAR(paths[1].length, 7.0, 1e-9);
  EXPECT_NEAR(paths[2].length, 8.0, 1e-9);
  // C-D-F-H and C-E-D-F-H both have length 8; the tie goes to the smaller arc sequence (C->D is arc 0).
  EXPECT_EQ(paths[2].nodes, std::vector<NodeId>({ex.c, ex.d, ex.f, ex.h}));
  for (const auto& p : paths)
    expectValidSimplePath(ex.g, p, ex.c, ex.h);
}

TEST(LaneGraphYen, WikipediaExampleAllPaths)
{
  YenExample ex;
  // Simple C -> H paths: CEFH 5, CEGH 7, CDFH 8, CEDFH 8, CEFGH 8, CDFGH 11, CEDFGH 11.
  const auto paths = ex.g.kShortestPaths(ex.c, ex.h, 100);
  ASSERT_EQ(paths.size(), 7u);
  const std::vector<double> expected{5, 7, 8, 8, 8, 11, 11};
  for (std::size_t i = 0; i < paths.size(); ++i)
  {
    EXPECT_NEAR(paths[i].length, expected[i], 1e-9) << i;
    expectValidSimplePath(ex.g, paths[i], ex.c, ex.h);
  }
  expectSortedDistinct(paths);
}

TEST(LaneGraphYen, FirstPathIsShortestPath)
{
  YenExample ex;
  const auto paths = ex.g.kShortestPaths(ex.c, ex.h, 1);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].arcs, ex.g.shortestPath(ex.c, ex.h).arcs);
}

TEST(LaneGraphYen, KZeroGivesNothing)
{
  YenExample ex;
  EXPECT_TRUE(ex.g.kShortestPaths(ex.c, ex.h, 0).empty());
}

TEST(LaneGraphYen, FromEqualsToGivesTrivialPath)
{
  LaneGraph g = makeGrid(3, 3);
  const auto paths = g.kShortestPaths(4, 4, 5);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].nodes, std::vector<NodeId>({4}));
  EXPECT_TRUE(paths[0].arcs.empty());
  EXPECT_DOUBLE_EQ(paths[0].length, 0.0);
}

TEST(LaneGraphYen, UnreachableGivesNothing)
{
  LaneGraph g = makeGrid(2, 2);
  g.addNode({9, 9});
  EXPECT_TRUE(g.kShortestPaths(0, 4, 3).empty());
  EXPECT_TRUE(g.kShortestPaths(4, 0, 3).empty());
}

TEST(LaneGraphYen, RingHasTwoPaths)
{
  LaneGraph g;
  auto n = addStackedNodes(g, 6);
  for (int i = 0; i < 6; ++i)
    addArcWithLength(g, n[i], n[(i + 1) % 6], 1.0);
  const auto paths = g.kShortestPaths(n[0], n[2], 10);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_NEAR(paths[0].length, 2.0, 1e-9);
  EXPECT_NEAR(paths[1].length, 4.0, 1e-9);
  EXPECT_EQ(paths[0].nodes, std::vector<NodeId>({0, 1, 2}));
  EXPECT_EQ(paths[1].nodes, std::vector<NodeId>({0, 5, 4, 3, 2}));
}

TEST(LaneGraphYen, GridHasSixShortestCornerPaths)
{
  // 3x3 unit grid: C(4,2) = 6 monotone corner-to-corner paths of length 4; the next are 6 long.
  LaneGraph g = makeGrid(3, 3);
  const auto paths = g.kShortestPaths(0, 8, 8);
  ASSERT_EQ(paths.size(), 8u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_NEAR(paths[i].length, 4.0, kTol) << i;
  EXPECT_NEAR(paths[6].length, 6.0, kTol);
  EXPECT_NEAR(paths[7].length, 6.0, kTol);
  for (const auto& p : paths)
    expectValidSimplePath(g, p, 0, 8);
  expectSortedDistinct(paths);
}

TEST(LaneGraphYen, LineHasOnePath)
{
  LaneGraph g;
  for (int i = 0; i < 4; ++i)
    g.addNode({static_cast<double>(i), 0});
  for (NodeId i = 0; i + 1 < 4; ++i)
    g.addArc(i, i + 1, {}, 1, false);
  const auto paths = g.kShortestPaths(3, 0, 5);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].nodes, std::vector<NodeId>({3, 2, 1, 0}));
}

TEST(LaneGraphYen, DeterministicAcrossCalls)
{
  LaneGraph g = makeGrid(4, 4);
  const auto a = g.kShortestPaths(0, 15, 10);
  const auto b = g.kShortestPaths(0, 15, 10);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].arcs, b[i].arcs);
}

TEST(LaneGraphYen, LargeGridIsQuickAndValid)
{
  // 45 x 45 grid (2025 nodes) with varied lengths: the scheduler's online case.
  const int side = 45;
  LaneGraph g;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
      g.addNode({c + jitter(rng), r + jitter(rng)});
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
    {
      const NodeId n = static_cast<NodeId>(r * side + c);
      if (c + 1 < side)
        g.addArc(n, n + 1, {}, 1, false);
      if (r + 1 < side)
        g.addArc(n, n + side, {}, 1, (r + c) % 7 == 0);
    }
  const NodeId from = 3;
  const NodeId to = static_cast<NodeId>(side * side - 5);
  const auto paths = g.kShortestPaths(from, to, 5);
  ASSERT_EQ(paths.size(), 5u);
  EXPECT_NEAR(paths[0].length, g.shortestPath(from, to).length, 1e-9);
  EXPECT_NEAR(paths[0].length, g.distancesFrom(from)[to], 1e-9);
  for (const auto& p : paths)
    expectValidSimplePath(g, p, from, to);
  expectSortedDistinct(paths);
}

// ---------------------------------------------------------------- randomized property test

/// All simple from -> to path lengths by depth-first enumeration, sorted.
std::vector<double> bruteForceLengths(const LaneGraph& g, NodeId from, NodeId to)
{
  // Independent adjacency built from the arc list, not from outArcs().
  std::vector<std::vector<std::pair<NodeId, double>>> adj(g.nodes().size());
  for (const LaneArc& a : g.arcs())
  {
    adj[a.from].push_back({a.to, a.length});
    if (!a.oneway)
      adj[a.to].push_back({a.from, a.length});
  }
  std::vector<double> lengths;
  std::vector<char> on_path(g.nodes().size(), 0);
  std::function<void(NodeId, double)> dfs = [&](NodeId u, double len)
  {
    if (u == to)
    {
      lengths.push_back(len);
      return;
    }
    on_path[u] = 1;
    for (const auto& [v, w] : adj[u])
      if (!on_path[v])
        dfs(v, len + w);
    on_path[u] = 0;
  };
  dfs(from, 0.0);
  std::sort(lengths.begin(), lengths.end());
  return lengths;
}

TEST(LaneGraphYen, RandomGraphsMatchBruteForce)
{
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 400; ++trial)
  {
    LaneGraph g;
    const int n = std::uniform_int_distribution<int>(1, 8)(rng);
    auto ids = addStackedNodes(g, n);
    if (n >= 2)
    {
      const int m = std::uniform_int_distribution<int>(0, 2 * n + 4)(rng);
      std::uniform_int_distribution<int> pick(0, n - 1);
      // Few distinct lengths so that ties are common.
      std::uniform_int_distribution<int> len(1, 6);
      for (int i = 0; i < m; ++i)
      {
        const int a = pick(rng);
        int b = pick(rng);
        if (a == b)
          b = (b + 1) % n;
        addArcWithLength(g, ids[a], ids[b], 0.5 * len(rng), rng() % 3 == 0);
      }
    }
    const NodeId from = static_cast<NodeId>(std::uniform_int_distribution<int>(0, n - 1)(rng));
    const NodeId to = static_cast<NodeId>(std::uniform_int_distribution<int>(0, n - 1)(rng));
    const std::size_t k = std::uniform_int_distribution<std::size_t>(1, 12)(rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + " n=" + std::to_string(n) +
                 " arcs=" + std::to_string(g.arcs().size()) + " from=" + std::to_string(from) +
                 " to=" + std::to_string(to) + " k=" + std::to_string(k));

    const std::vector<double> expected = bruteForceLengths(g, from, to);
    const auto paths = g.kShortestPaths(from, to, k);
    ASSERT_EQ(paths.size(), std::min(k, expected.size()));
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
      EXPECT_NEAR(paths[i].length, expected[i], 1e-6) << "path " << i;
      expectValidSimplePath(g, paths[i], from, to);
    }
    expectSortedDistinct(paths);

    const GraphPath sp = g.shortestPath(from, to);
    if (expected.empty())
    {
      EXPECT_TRUE(sp.empty());
      EXPECT_EQ(g.distancesFrom(from)[to], kInf);
    }
    else
    {
      expectValidSimplePath(g, sp, from, to);
      EXPECT_NEAR(sp.length, expected.front(), 1e-6);
      EXPECT_NEAR(g.distancesFrom(from)[to], expected.front(), 1e-6);
    }
  }
}

TEST(PathCacheTest, TheGraphsOwnAnswersKeptUntilTrimmed)
{
  // A grid has many shortest paths of one length: the cache must give the graph's, ties and all.
  const LaneGraph g = makeGrid(5, 6);
  PathCache cache(g, 10);
  for (NodeId from = 0; from < g.nodes().size(); from += 7)
    for (NodeId to = 0; to < g.nodes().size(); ++to)
    {
      const GraphPath& kept = cache.shortestPath(from, to);
      const GraphPath fresh = g.shortestPath(from, to);
      EXPECT_EQ(kept.arcs, fresh.arcs);
      EXPECT_EQ(kept.nodes, fresh.nodes);
      EXPECT_EQ(kept.length, fresh.length);
    }
  const GraphPath& first = cache.shortestPath(0, 29);
  EXPECT_EQ(&cache.shortestPath(0, 29), &first);  // the same one: kept, and valid until trim()
  EXPECT_EQ(cache.distancesFrom(3), g.distancesFrom(3));
  cache.trim();  // 150 paths kept, more than 10: it starts over
  EXPECT_EQ(cache.shortestPath(0, 29).arcs, g.shortestPath(0, 29).arcs);
}

}  // namespace
}  // namespace map_processing
