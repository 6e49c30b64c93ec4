#pragma once
// Lane graphs for the tests and benchmarks: a builder for hand-made layouts with named nodes, and generated
// grids and rings with docks (leaves, one per vehicle) and stations.
#include <cmath>
#include <initializer_list>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "map_processing/fleet.h"
#include "map_processing/lane_graph.h"

namespace task_scheduler
{
namespace testing
{
using map_processing::ArcId;
using map_processing::LaneGraph;
using map_processing::NodeId;
using map_processing::NodeKind;
using map_processing::Point2;

/// Table I vehicle, as map_processing's GraphParams: nodes closer than 1.262 m merge.
constexpr double kVehicleLength = map_processing::kTableIVehicleLength;
constexpr double kVehicleGap = 0.5;

/// Hand-made layouts with named nodes.
class GraphBuilder
{
public:
  NodeId node(const std::string& name, double x, double y, NodeKind kind = NodeKind::Intersection)
  {
    const NodeId id = graph_.addNode({x, y}, kind, kind == NodeKind::Intersection ? "" : name);
    ids_[name] = id;
    return id;
  }
  ArcId arc(const std::string& a, const std::string& b, std::uint32_t capacity = 1, bool oneway = false)
  {
    return graph_.addArc(id(a), id(b), {}, capacity, oneway);
  }
  /// An arc bending through via (for parallel arcs between the same nodes).
  ArcId curvedArc(const std::string& a, const std::string& b, Point2 via, std::uint32_t capacity = 1,
                  bool oneway = false)
  {
    return graph_.addArc(id(a), id(b), {graph_.node(id(a)).position, via, graph_.node(id(b)).position}, capacity,
                         oneway);
  }
  /// An arc along the given points between its nodes.
  ArcId polyArc(const std::string& a, const std::string& b, std::vector<Point2> via, std::uint32_t capacity = 1,
                bool oneway = false)
  {
    via.insert(via.begin(), graph_.node(id(a)).position);
    via.push_back(graph_.node(id(b)).position);
    return graph_.addArc(id(a), id(b), std::move(via), capacity, oneway);
  }
  NodeId id(const std::string& name) const
  {
    const auto it = ids_.find(name);
    if (it == ids_.end())
      throw std::invalid_argument("GraphBuilder: no node " + name);
    return it->second;
  }
  std::vector<NodeId> path(std::initializer_list<const char*> names) const
  {
    std::vector<NodeId> nodes;
    for (const char* n : names)
      nodes.push_back(id(n));
    return nodes;
  }
  const LaneGraph& graph() const { return graph_; }

private:
  LaneGraph graph_;
  std::map<std::string, NodeId> ids_;
};

/// A generated layout: the graph, one dock per vehicle, and stations to visit.
struct Layout
{
  LaneGraph graph;
  std::vector<NodeId> docks;
  std::vector<NodeId> stations;
};

inline std::uint32_t capacityOf(double length)
{
  return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::floor(length / (kVehicleLength + kVehicleGap))));
}

/// cols x rows grid of two-way lanes, spacing metres apart (capacity from length). Docks are leaves 1.5 m straight
/// out of distinct border nodes, stations leaves 1.4 m diagonally off distinct inner nodes. With squeeze, some inner
/// columns are only 1 m apart, so that their nodes merge into clusters (docks then only on the left and right
/// borders, which keep their spacing).
inline Layout gridLayout(int cols, int rows, double spacing, int docks, int stations, std::mt19937& rng,
                         bool squeeze = false)
{
  Layout layout;
  std::vector<double> xs(static_cast<std::size_t>(cols), 0.0);
  std::bernoulli_distribution squeezed(0.3);
  for (int i = 1; i < cols; ++i)
    xs[static_cast<std::size_t>(i)] =
      xs[static_cast<std::size_t>(i - 1)] + (squeeze && i >= 2 && i <= cols - 2 && squeezed(rng) ? 1.0 : spacing);
  auto at = [cols](int i, int j) { return static_cast<NodeId>(j * cols + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      layout.graph.addNode({xs[static_cast<std::size_t>(i)], j * spacing});
  auto link = [&layout](NodeId a, NodeId b)
  {
    const double length = map_processing::distance(layout.graph.node(a).position, layout.graph.node(b).position);
    layout.graph.addArc(a, b, {}, capacityOf(length), false);
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
    {
      if (i + 1 < cols)
        link(at(i, j), at(i + 1, j));
      if (j + 1 < rows)
        link(at(i, j), at(i, j + 1));
    }

  struct Spot
  {
    NodeId node;
    Point2 out;
  };
  std::vector<Spot> border;
  std::vector<NodeId> inner;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
    {
      if (i == 0 || i + 1 == cols)
        border.push_back({at(i, j), {i == 0 ? -1.0 : 1.0, 0.0}});
      else if (j == 0 || j + 1 == rows)
      {
        if (!squeeze)
          border.push_back({at(i, j), {0.0, j == 0 ? -1.0 : 1.0}});
      }
      else
        inner.push_back(at(i, j));
    }
  std::shuffle(border.begin(), border.end(), rng);
  std::shuffle(inner.begin(), inner.end(), rng);
  if (static_cast<std::size_t>(docks) > border.size())
    throw std::invalid_argument("gridLayout: more docks than border nodes");
  for (int d = 0; d < docks; ++d)
  {
    const Spot& spot = border[static_cast<std::size_t>(d)];
    const Point2 p = layout.graph.node(spot.node).position;
    const NodeId dock = layout.graph.addNode(p + 1.5 * spot.out, NodeKind::Dock, "Dock-" + std::to_string(d + 1));
    layout.graph.addArc(spot.node, dock, {}, capacityOf(1.5), false);
    layout.docks.push_back(dock);
  }
  if (static_cast<std::size_t>(stations) > inner.size())
    throw std::invalid_argument("gridLayout: more stations than inner nodes");
  for (int s = 0; s < stations; ++s)
  {
    const NodeId n = inner[static_cast<std::size_t>(s)];
    const Point2 p = layout.graph.node(n).position;
    const NodeId station =
      layout.graph.addNode(p + Point2{0.99, 0.99}, NodeKind::Loading, "Station-" + std::to_string(s + 1), "A");
    layout.graph.addArc(n, station, {}, capacityOf(1.4), false);
    layout.stations.push_back(station);
  }
  return layout;
}

/// A ring of n nodes about spacing metres apart, one-way (counter-clockwise) or two-way. Docks (at most n) are
/// leaves 1.5 m outside distinct ring nodes, stations (at most n) leaves 1.5 m inside.
inline Layout ringLayout(int n, double spacing, bool oneway, int docks, int stations)
{
  if (docks > n || stations > n)
    throw std::invalid_argument("ringLayout: at most one dock and one station per ring node");
  Layout layout;
  const double pi = 3.14159265358979;
  const double radius = spacing / (2.0 * std::sin(pi / n));
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * pi * i / n;
    layout.graph.addNode({radius * std::cos(a), radius * std::sin(a)});
  }
  for (int i = 0; i < n; ++i)
    layout.graph.addArc(static_cast<NodeId>(i), static_cast<NodeId>((i + 1) % n), {}, capacityOf(spacing), oneway);
  auto leaf = [&layout, radius](int i, double offset, NodeKind kind, const std::string& name)
  {
    const NodeId ring = static_cast<NodeId>(i);
    const Point2 p = layout.graph.node(ring).position;
    const NodeId leaf_node =
      layout.graph.addNode(((radius + offset) / radius) * p, kind, name, kind == NodeKind::Loading ? "A" : "");
    layout.graph.addArc(ring, leaf_node, {}, 1, false);
    return leaf_node;
  };
  for (int d = 0; d < docks; ++d)
    layout.docks.push_back(leaf(d * n / docks, 1.5, NodeKind::Dock, "Dock-" + std::to_string(d + 1)));
  for (int s = 0; s < stations; ++s)
    layout.stations.push_back(
      leaf((2 * s + 1) * n / (2 * stations) % n, -1.5, NodeKind::Loading, "Station-" + std::to_string(s + 1)));
  return layout;
}

/// Two single-lane corridors N-S and E-W crossing at X (arms 3 m), a dock beyond each arm.
inline GraphBuilder crossingLayout()
{
  GraphBuilder b;
  b.node("X", 0, 0);
  b.node("N", 0, 3);
  b.node("S", 0, -3);
  b.node("E", 3, 0);
  b.node("W", -3, 0);
  b.node("DN", 0, 5, NodeKind::Dock);
  b.node("DE", 5, 0, NodeKind::Dock);
  b.node("DS", 0, -5, NodeKind::Dock);
  b.node("DW", -5, 0, NodeKind::Dock);
  for (const char* arm : {"N", "S", "E", "W"})
    b.arc("X", arm);
  b.arc("N", "DN");
  b.arc("E", "DE");
  b.arc("S", "DS");
  b.arc("W", "DW");
  return b;
}

/// Square U X Z Y (4 m) with the diagonal X-Y; docks DV off U and DW off X, station S off Y: the
/// layout where the modified Banker's test grants what the Banker's denies.
inline GraphBuilder squareLayout()
{
  GraphBuilder b;
  b.node("U", 0, 0);
  b.node("X", 4, 0);
  b.node("Z", 4, 4);
  b.node("Y", 0, 4);
  b.node("DV", -2, 0, NodeKind::Dock);
  b.node("DW", 6, 0, NodeKind::Dock);
  b.node("S", -2, 4, NodeKind::Loading);
  b.arc("U", "X");
  b.arc("X", "Z");
  b.arc("Z", "Y");
  b.arc("Y", "U");
  b.arc("X", "Y");
  b.arc("U", "DV");
  b.arc("X", "DW");
  b.arc("Y", "S");
  return b;
}

/// A row of docks side by side: junctions J1..Jn `pitch` apart along a lane on y = 0, dock Di `spur` metres
/// north of Ji; the lane goes on 3 m west to W and 3 m east to E, with a loading station S 2.5 m north of W
/// and a truck T 2.5 m north of E. Arc polylines are straight.
inline GraphBuilder dockRowLayout(int docks, double pitch, double spur)
{
  GraphBuilder b;
  const double east = (docks - 1) * pitch + 3.0;
  b.node("W", -3.0, 0.0);
  b.node("E", east, 0.0);
  b.node("S", -3.0, 2.5, NodeKind::Loading);
  b.node("T", east, 2.5, NodeKind::Unloading);
  std::string previous = "W";
  for (int k = 1; k <= docks; ++k)
  {
    const std::string j = "J" + std::to_string(k), d = "D" + std::to_string(k);
    b.node(j, (k - 1) * pitch, 0.0);
    b.node(d, (k - 1) * pitch, spur, NodeKind::Dock);
    b.arc(previous, j, capacityOf(k == 1 ? 3.0 : pitch));
    b.arc(j, d);
    previous = j;
  }
  b.arc(previous, "E", capacityOf(3.0));
  b.arc("W", "S", capacityOf(2.5));
  b.arc("E", "T", capacityOf(2.5));
  return b;
}

}  // namespace testing
}  // namespace task_scheduler
