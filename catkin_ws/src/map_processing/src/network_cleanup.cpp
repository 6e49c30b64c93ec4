#include "map_processing/network_cleanup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "map_processing/polyline_simplify.h"

namespace map_processing
{
namespace
{
bool isIntersection(const LaneNetwork& net, int n)
{
  return net.node(n).alive && net.node(n).kind == NodeKind::Intersection;
}

/// Whether every point of `line` (sampled every step) lies within tolerance of `other`.
bool within(const Polyline& line, const Polyline& other, double tolerance, double step)
{
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    const Point2 a = line[k - 1];
    const Point2 b = line[k];
    const int samples = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int s = 0; s <= samples; ++s)
      if (distanceToPolyline(a + (static_cast<double>(s) / samples) * (b - a), other) > tolerance)
        return false;
  }
  return true;
}

/// Parallel edges that are the same lane for practical purposes (Hausdorff distance below tolerance).
bool sameLane(const Polyline& x, const Polyline& y, double tolerance)
{
  if (std::fabs(polylineLength(x) - polylineLength(y)) >= tolerance)
    return false;
  const double step = std::max(0.25 * tolerance, 0.01);
  return within(x, y, tolerance, step) && within(y, x, tolerance, step);
}

/// Spatial hash of node positions, for near pairs without an all-pairs search.
class NodeBuckets
{
public:
  explicit NodeBuckets(double cell) : cell_(cell) {}
  void insert(int n, Point2 p) { buckets_[key(p, 0, 0)].push_back(n); }
  /// Calls visit(n) for every node inserted in the 3 x 3 buckets around p (dead ones included).
  template <typename Visit>
  void around(Point2 p, Visit visit) const
  {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
      {
        const auto found = buckets_.find(key(p, dx, dy));
        if (found != buckets_.end())
          for (int n : found->second)
            visit(n);
      }
  }

private:
  std::int64_t key(Point2 p, int dx, int dy) const
  {
    const std::int64_t x = static_cast<std::int64_t>(std::floor(p.x / cell_)) + dx;
    const std::int64_t y = static_cast<std::int64_t>(std::floor(p.y / cell_)) + dy;
    return x * 73856093LL ^ y * 19349663LL;  // collisions only cost extra distance checks
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> buckets_;
};

/// Merges a and b into a new node at pos; returns it.
int contract(LaneNetwork& net, const ClearanceGrid& grid, double clearance, int a, int b, Point2 pos)
{
  const int m = net.addNode(pos);
  std::vector<int> incident = net.node(a).edges;
  incident.insert(incident.end(), net.node(b).edges.begin(), net.node(b).edges.end());
  std::sort(incident.begin(), incident.end());
  incident.erase(std::unique(incident.begin(), incident.end()), incident.end());
  for (int e : incident)
  {
    const NetEdge edge = net.edge(e);
    const bool from_merged = edge.a == a || edge.a == b;
    const bool to_merged = edge.b == a || edge.b == b;
    // The edge now starts at pos instead of its old end. Where pos sees the edge's next
    // vertex with clearance it goes straight there; otherwise the old end stays a vertex (the
    // way from pos to it is clear, pos lying on the clear segment a-b). Keeping it always
    // would leave hooks by which neighbouring edges cross just beside the node.
    Polyline points = edge.points;
    if (from_merged)
    {
      if (points.size() > 2 && grid.segmentClear(pos, points[1], clearance))
        points.front() = pos;
      else
        points.insert(points.begin(), pos);
    }
    if (to_merged)
    {
      if (points.size() > 2 && grid.segmentClear(points[points.size() - 2], pos, clearance))
        points.back() = pos;
      else
        points.push_back(pos);
    }
    Polyline deduplicated;
    for (const Point2& p : points)
      if (deduplicated.empty() || distance(deduplicated.back(), p) > 1e-9)
        deduplicated.push_back(p);
    if (deduplicated.size() < 2)
      deduplicated.push_back(pos);
    net.removeEdge(e);
    net.addEdge(from_merged ? m : edge.a, to_merged ? m : edge.b, std::move(deduplicated), edge.approach);
  }
  net.removeNode(a);
  net.removeNode(b);
  return m;
}

/// After a merge: drops m's short loops and near-identical parallel edges.
void tidyAround(LaneNetwork& net, int m, double merge_distance, double min_loop_length)
{
  std::vector<int> incident = net.node(m).edges;
  std::sort(incident.begin(), incident.end());
  incident.erase(std::unique(incident.begin(), incident.end()), incident.end());
  for (int e : incident)
    if (net.edge(e).alive && net.edge(e).a == net.edge(e).b && net.length(e) < min_loop_length)
      net.removeEdge(e);

  std::map<int, std::vector<int>> by_other_end;
  for (int e : net.node(m).edges)
    by_other_end[net.otherEnd(e, m)].push_back(e);
  for (auto& [other, edges] : by_other_end)
  {
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    if (other == m || edges.size() < 2)
      continue;
    std::sort(edges.begin(), edges.end(), [&](int x, int y) { return net.length(x) < net.length(y); });
    for (std::size_t k = 1; k < edges.size(); ++k)
      for (std::size_t s = 0; s < k; ++s)
        if (net.edge(edges[s]).alive &&
            sameLane(net.pointsFrom(edges[s], m), net.pointsFrom(edges[k], m), merge_distance))
        {
          net.removeEdge(edges[k]);
          break;
        }
  }
}

}  // namespace

int suppressDegreeTwoNodes(LaneNetwork& net, bool allow_loops)
{
  int removed = 0;
  const int count = net.nodeCount();
  for (int n = 0; n < count; ++n)
    if (isIntersection(net, n) && net.degree(n) == 2 && net.suppressNode(n, allow_loops))
      ++removed;
  return removed;
}

int pruneShortSpurs(LaneNetwork& net, double min_length)
{
  int total = 0;
  while (true)
  {
    suppressDegreeTwoNodes(net, true);
    // All short spurs of a junction go in the same round: at the end of a rectangular aisle the
    // skeleton forks towards both corners, and removing one fork first would make the other
    // part of the aisle's lane, a hook towards a corner.
    std::map<int, std::vector<int>> spurs;  // junction -> spur edges
    for (int n = 0; n < net.nodeCount(); ++n)
    {
      if (!isIntersection(net, n) || net.degree(n) != 1)
        continue;
      const int e = net.node(n).edges[0];
      const int junction = net.otherEnd(e, n);
      if (net.degree(junction) >= 3 && net.length(e) < min_length)
        spurs[junction].push_back(e);
    }
    int removed = 0;
    for (auto& [junction, edges] : spurs)
    {
      if (static_cast<int>(edges.size()) >= net.degree(junction))
      {
        // Nothing but short branches: keep the longest, the junction then ends a lane.
        std::sort(edges.begin(), edges.end(), [&](int x, int y) { return net.length(x) < net.length(y); });
        edges.pop_back();
      }
      for (int e : edges)
      {
        net.removeNode(net.otherEnd(e, junction));
        ++removed;
      }
    }
    if (removed == 0)
      return total;
    total += removed;
  }
}

int mergeCloseNodes(LaneNetwork& net, const ClearanceGrid& grid, double merge_distance, double clearance,
                    double min_loop_length)
{
  if (!(merge_distance > 0.0))
    return 0;
  NodeBuckets buckets(merge_distance);
  using Pair = std::tuple<double, int, int>;
  std::priority_queue<Pair, std::vector<Pair>, std::greater<Pair>> pairs;
  auto addPairs = [&](int n)
  {
    const Point2 p = net.node(n).position;
    buckets.around(p,
                   [&](int other)
                   {
                     if (other != n && isIntersection(net, other))
                     {
                       const double d = distance(p, net.node(other).position);
                       if (d < merge_distance)
                         pairs.emplace(d, std::min(n, other), std::max(n, other));
                     }
                   });
  };
  for (int n = 0; n < net.nodeCount(); ++n)
    if (isIntersection(net, n))
      buckets.insert(n, net.node(n).position);
  for (int n = 0; n < net.nodeCount(); ++n)
    if (isIntersection(net, n))
      addPairs(n);

  int merges = 0;
  while (!pairs.empty())
  {
    const auto [d, a, b] = pairs.top();
    pairs.pop();
    if (!isIntersection(net, a) || !isIntersection(net, b))
      continue;
    const Point2 pa = net.node(a).position;
    const Point2 pb = net.node(b).position;
    if (!grid.segmentClear(pa, pb, clearance))
      continue;
    // Weighted by degree: a crossing absorbing a stub stays where the crossing is, two halves
    // of one wide crossing meet in the middle.
    const double wa = std::max(1, net.degree(a));
    const double wb = std::max(1, net.degree(b));
    const Point2 pos = (1.0 / (wa + wb)) * (wa * pa + wb * pb);
    const int m = contract(net, grid, clearance, a, b, pos);
    tidyAround(net, m, merge_distance, min_loop_length);
    buckets.insert(m, pos);
    addPairs(m);
    ++merges;
  }
  return merges;
}

int dropShortLoops(LaneNetwork& net, double min_length)
{
  int removed = 0;
  for (int e = 0; e < net.edgeCount(); ++e)
    if (net.edge(e).alive && net.edge(e).a == net.edge(e).b && net.length(e) < min_length)
    {
      net.removeEdge(e);
      ++removed;
    }
  return removed;
}

void simplifyEdges(LaneNetwork& net, const ClearanceGrid& grid, double tolerance, double clearance, double end_radius)
{
  for (int e = 0; e < net.edgeCount(); ++e)
  {
    NetEdge& edge = net.edge(e);
    if (edge.alive && edge.points.size() > 2)
      edge.points =
        straightenEnds(simplifyPolyline(edge.points, tolerance, grid, clearance), end_radius, grid, clearance);
  }
}

int removeDeadEnds(LaneNetwork& net)
{
  std::vector<int> stack;
  for (int n = 0; n < net.nodeCount(); ++n)
    if (isIntersection(net, n) && net.degree(n) <= 1)
      stack.push_back(n);
  int removed = 0;
  while (!stack.empty())
  {
    const int n = stack.back();
    stack.pop_back();
    if (!isIntersection(net, n) || net.degree(n) > 1)
      continue;
    if (net.degree(n) == 1)
    {
      const int other = net.otherEnd(net.node(n).edges[0], n);
      if (!isIntersection(net, other) && net.degree(other) == 1)
        continue;  // the station's only way out
      net.removeNode(n);
      if (isIntersection(net, other) && net.degree(other) <= 1)
        stack.push_back(other);
    }
    else
    {
      net.removeNode(n);
    }
    ++removed;
  }
  return removed;
}

void splitLoops(LaneNetwork& net)
{
  const int count = net.edgeCount();
  for (int e = 0; e < count; ++e)
  {
    const NetEdge& edge = net.edge(e);
    if (!edge.alive || edge.a != edge.b)
      continue;
    const double half = 0.5 * net.length(e);
    if (!(half > 0.0) || edge.points.size() < 2)
    {
      net.removeEdge(e);
      continue;
    }
    double walked = 0.0;
    for (std::size_t k = 1; k < edge.points.size(); ++k)
    {
      const double step = distance(edge.points[k - 1], edge.points[k]);
      if (walked + step >= half && step > 0.0)
      {
        const Point2 q = edge.points[k - 1] + ((half - walked) / step) * (edge.points[k] - edge.points[k - 1]);
        net.splitEdge(e, k - 1, q);
        break;
      }
      walked += step;
    }
  }
}

int dropComponentsWithoutStations(LaneNetwork& net)
{
  int count = 0;
  const std::vector<int> label = net.componentLabels(&count);
  std::vector<char> has_station(count, 0);
  bool any = false;
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.node(n).alive && net.node(n).kind != NodeKind::Intersection)
    {
      has_station[label[n]] = 1;
      any = true;
    }
  if (!any)
    return 0;
  int removed = 0;
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.node(n).alive && !has_station[label[n]])
    {
      net.removeNode(n);
      ++removed;
    }
  return removed;
}

}  // namespace map_processing
