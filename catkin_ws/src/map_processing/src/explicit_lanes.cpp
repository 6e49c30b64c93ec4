#include "map_processing/explicit_lanes.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <vector>

#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
std::string metres(double value)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << value;
  return out.str();
}

/// A place where a lane is cut: at parameter u (segment index + fraction) of lane `lane`.
struct Cut
{
  int lane = 0;
  double u = 0.0;
  Point2 position;
  bool end = false;  ///< a lane's own end, rather than a point of its interior
};

struct UnionFind
{
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x)
  {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

/// Length along a lane between parameters u0 <= u1.
double lengthBetween(const Polyline& lane, double u0, double u1)
{
  auto point = [&lane](double u)
  {
    const std::size_t k = std::min(static_cast<std::size_t>(u), lane.size() - 2);
    return lane[k] + (u - k) * (lane[k + 1] - lane[k]);
  };
  Polyline part{point(u0)};
  for (std::size_t v = static_cast<std::size_t>(u0) + 1; static_cast<double>(v) < u1; ++v)
    part.push_back(lane[v]);
  part.push_back(point(u1));
  return polylineLength(part);
}

void checkClearance(const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params, int lane,
                    const Polyline& line)
{
  const double clearance = params.clearance();
  for (std::size_t k = 1; k < line.size(); ++k)
    if (!grid.segmentClear(line[k - 1], line[k], clearance))
    {
      Point2 where = line[k - 1];
      const double worst = grid.segmentMinClearance(line[k - 1], line[k], &where);
      throw GraphBuildError(plan.source, "lane " + std::to_string(lane),
                            "violates the clearance at (" + metres(where.x) + ", " + metres(where.y) +
                              "): " + metres(std::max(0.0, worst)) + " m from walls and obstacles, " +
                              params.footprintName() + " needs " + metres(clearance) + " m (" +
                              metres(clearance - std::max(0.0, worst)) + " m more)");
    }
}

}  // namespace

LaneNetwork networkFromLanes(const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params)
{
  const double tolerance = params.lane_snap_tolerance;

  std::vector<Polyline> lanes;
  for (std::size_t k = 0; k < plan.lanes.size(); ++k)
  {
    Polyline line;
    for (const Point2& p : plan.lanes[k])
      if (line.empty() || distance(line.back(), p) > 1e-9)
        line.push_back(p);
    if (line.size() < 2)
      throw GraphBuildError(plan.source, "lane " + std::to_string(k), "has fewer than two distinct points");
    checkClearance(plan, grid, params, static_cast<int>(k), line);
    lanes.push_back(std::move(line));
  }

  std::vector<Cut> cuts;
  for (std::size_t k = 0; k < lanes.size(); ++k)
  {
    cuts.push_back({static_cast<int>(k), 0.0, lanes[k].front(), true});
    cuts.push_back({static_cast<int>(k), static_cast<double>(lanes[k].size() - 1), lanes[k].back(), true});
  }

  struct Segment
  {
    int lane;
    std::size_t index;
    Point2 a, b;
  };
  std::vector<Segment> segments;
  for (std::size_t k = 0; k < lanes.size(); ++k)
    for (std::size_t s = 0; s + 1 < lanes[k].size(); ++s)
      segments.push_back({static_cast<int>(k), s, lanes[k][s], lanes[k][s + 1]});

  // Crossings. Neighbouring segments of one lane share a vertex, not a crossing.
  for (std::size_t x = 0; x < segments.size(); ++x)
    for (std::size_t y = x + 1; y < segments.size(); ++y)
    {
      const Segment& p = segments[x];
      const Segment& q = segments[y];
      if (p.lane == q.lane && q.index == p.index + 1)
        continue;
      if (std::max(p.a.x, p.b.x) < std::min(q.a.x, q.b.x) || std::max(q.a.x, q.b.x) < std::min(p.a.x, p.b.x) ||
          std::max(p.a.y, p.b.y) < std::min(q.a.y, q.b.y) || std::max(q.a.y, q.b.y) < std::min(p.a.y, p.b.y))
        continue;
      const Point2 r = p.b - p.a;
      const Point2 s = q.b - q.a;
      const double denominator = cross(r, s);
      if (std::fabs(denominator) < 1e-12 * norm(r) * norm(s))
        continue;  // parallel: touching ends are found below
      const double t = cross(q.a - p.a, s) / denominator;
      const double u = cross(q.a - p.a, r) / denominator;
      if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0)
        continue;
      const Point2 at = p.a + t * r;
      cuts.push_back({p.lane, p.index + t, at, false});
      cuts.push_back({q.lane, q.index + u, at, false});
    }

  // A lane ending on (or just short of) another lane joins it there.
  const std::size_t ends = 2 * lanes.size();
  for (std::size_t c = 0; c < ends; ++c)
  {
    const Cut end = cuts[c];
    const std::size_t own = end.u == 0.0 ? 0 : lanes[end.lane].size() - 2;  // the end's own segment
    for (const Segment& seg : segments)
    {
      if (seg.lane == end.lane && seg.index == own)
        continue;
      const Point2 ab = seg.b - seg.a;
      const double len2 = dot(ab, ab);
      const double t = len2 > 0.0 ? std::clamp(dot(end.position - seg.a, ab) / len2, 0.0, 1.0) : 0.0;
      const Point2 foot = seg.a + t * ab;
      if (distance(foot, end.position) <= tolerance)
        cuts.push_back({seg.lane, seg.index + t, foot, false});
    }
  }

  // Nodes: cuts within tolerance of each other.
  UnionFind groups(cuts.size());
  for (std::size_t x = 0; x < cuts.size(); ++x)
    for (std::size_t y = x + 1; y < cuts.size(); ++y)
      if (distance(cuts[x].position, cuts[y].position) <= tolerance)
        groups.unite(x, y);

  LaneNetwork net;
  std::vector<int> node_of_root(cuts.size(), -1);
  std::vector<int> node_of(cuts.size(), -1);
  {
    // Position: mean of the members on a lane's interior (a crossing, or where an end touches
    // a lane), so lanes passing through keep their line; mean of the ends otherwise.
    std::vector<Point2> interior_sum(cuts.size());
    std::vector<Point2> end_sum(cuts.size());
    std::vector<int> interior_count(cuts.size(), 0);
    std::vector<int> end_count(cuts.size(), 0);
    for (std::size_t c = 0; c < cuts.size(); ++c)
    {
      const std::size_t root = groups.find(c);
      if (cuts[c].end)
      {
        end_sum[root] = end_sum[root] + cuts[c].position;
        ++end_count[root];
      }
      else
      {
        interior_sum[root] = interior_sum[root] + cuts[c].position;
        ++interior_count[root];
      }
    }
    for (std::size_t c = 0; c < cuts.size(); ++c)
    {
      const std::size_t root = groups.find(c);
      if (node_of_root[root] < 0)
      {
        const Point2 position = interior_count[root] > 0 ? (1.0 / interior_count[root]) * interior_sum[root]
                                                         : (1.0 / end_count[root]) * end_sum[root];
        node_of_root[root] = net.addNode(position);
      }
      node_of[c] = node_of_root[root];
    }
  }

  // Edges: each lane between consecutive cuts at different nodes.
  std::vector<std::vector<std::size_t>> cuts_of_lane(lanes.size());
  for (std::size_t c = 0; c < cuts.size(); ++c)
    cuts_of_lane[cuts[c].lane].push_back(c);
  for (std::size_t k = 0; k < lanes.size(); ++k)
  {
    std::vector<std::size_t>& order = cuts_of_lane[k];
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return cuts[x].u < cuts[y].u; });
    std::size_t previous = order.front();
    for (std::size_t o = 1; o < order.size(); ++o)
    {
      const std::size_t current = order[o];
      // Two cuts at one node a few centimetres apart are one cut; far apart along the lane
      // they close a loop (a ring lane), which stays an edge.
      if (node_of[current] == node_of[previous] &&
          lengthBetween(lanes[k], cuts[previous].u, cuts[current].u) <= 2.0 * tolerance)
        continue;
      Polyline points{net.node(node_of[previous]).position};
      for (std::size_t v = static_cast<std::size_t>(std::floor(cuts[previous].u)) + 1;
           static_cast<double>(v) < cuts[current].u; ++v)
        if (static_cast<double>(v) > cuts[previous].u)
          points.push_back(lanes[k][v]);
      points.push_back(net.node(node_of[current]).position);
      // Snapping moved the ends by up to the tolerance: the moved pieces must keep the clearance too.
      checkClearance(plan, grid, params, static_cast<int>(k), points);
      net.addEdge(node_of[previous], node_of[current], std::move(points));
      previous = current;
    }
  }
  // Nodes no lane piece uses (all cuts of a lane in one node: a lane shorter than the tolerance).
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.degree(n) == 0)
      net.removeNode(n);
  return net;
}

}  // namespace map_processing
