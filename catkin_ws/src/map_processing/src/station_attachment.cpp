#include "map_processing/station_attachment.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <vector>

#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
/// Points closer than this to an edge's end are that end.
constexpr double kAtEnd = 1e-3;

NodeKind nodeKind(StationKind kind)
{
  switch (kind)
  {
    case StationKind::Loading:
      return NodeKind::Loading;
    case StationKind::Unloading:
      return NodeKind::Unloading;
    case StationKind::Dock:
      break;
  }
  return NodeKind::Dock;
}

std::string metres(double value, int precision)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

std::string at(Point2 p)
{
  return "(" + metres(p.x, 2) + ", " + metres(p.y, 2) + ")";
}

/// A point of the network a station might attach to.
struct Candidate
{
  double distance = 0.0;
  int edge = -1;            ///< -1: an isolated node
  std::size_t segment = 0;  ///< edge: segment index; isolated node: node id
  Point2 point;
  bool operator>(const Candidate& other) const { return distance > other.distance; }
};

/// Whether segment [s, q] crosses or touches an edge of the network anywhere but at its end q.
/// An approach arc doing so would cross a lane without a node there: two vehicles could meet at
/// the crossing without the supervisor knowing of any shared resource.
bool crossesNetwork(const LaneNetwork& net, Point2 s, Point2 q)
{
  const Point2 r = q - s;
  const double length = norm(r);
  if (!(length > 0.0))
    return false;
  // The end within a millimetre of q is where the approach is meant to touch.
  const double end_margin = std::min(0.5, 1e-3 / length);
  const double lo_x = std::min(s.x, q.x);
  const double hi_x = std::max(s.x, q.x);
  const double lo_y = std::min(s.y, q.y);
  const double hi_y = std::max(s.y, q.y);
  for (int e = 0; e < net.edgeCount(); ++e)
  {
    const NetEdge& edge = net.edge(e);
    if (!edge.alive)
      continue;
    for (std::size_t k = 0; k + 1 < edge.points.size(); ++k)
    {
      const Point2 a = edge.points[k];
      const Point2 b = edge.points[k + 1];
      if (std::max(a.x, b.x) < lo_x || std::min(a.x, b.x) > hi_x || std::max(a.y, b.y) < lo_y ||
          std::min(a.y, b.y) > hi_y)
        continue;
      const Point2 d = b - a;
      const double denominator = cross(r, d);
      if (std::fabs(denominator) < 1e-12 * length * norm(d))
        continue;  // parallel: an approach along a lane ends on it, it does not cross it
      const double t = cross(a - s, d) / denominator;  // along the approach
      const double u = cross(a - s, r) / denominator;  // along the edge segment
      if (t >= 0.0 && t < 1.0 - end_margin && u >= 0.0 && u <= 1.0)
        return true;
    }
  }
  return false;
}

/// Nearest network point that station position s sees with clearance; found is false if none.
struct Approach
{
  bool found = false;
  double nearest = std::numeric_limits<double>::infinity();  ///< nearest network point, seen or not
  bool any_lane = false;
  Candidate best;
};

Approach findApproach(const LaneNetwork& net, const ClearanceGrid& grid, Point2 s, double clearance)
{
  // The exact nearest point of every segment plus samples along it: where the nearest point
  // is hidden behind a rack, a farther point of the same lane often is not.
  const double spacing = std::max(2.0 * grid.resolution(), 0.1);
  std::vector<Candidate> candidates;
  for (int e = 0; e < net.edgeCount(); ++e)
  {
    const NetEdge& edge = net.edge(e);
    if (!edge.alive || edge.approach)
      continue;
    for (std::size_t k = 0; k + 1 < edge.points.size(); ++k)
    {
      const Point2 a = edge.points[k];
      const Point2 b = edge.points[k + 1];
      const Point2 ab = b - a;
      const double len2 = dot(ab, ab);
      const double t = len2 > 0.0 ? std::clamp(dot(s - a, ab) / len2, 0.0, 1.0) : 0.0;
      const Point2 q = a + t * ab;
      candidates.push_back({distance(s, q), e, k, q});
      const int samples = static_cast<int>(std::ceil(std::sqrt(len2) / spacing));
      for (int i = 1; i < samples; ++i)
      {
        const Point2 p = a + (static_cast<double>(i) / samples) * ab;
        candidates.push_back({distance(s, p), e, k, p});
      }
    }
  }
  for (int n = 0; n < net.nodeCount(); ++n)
  {
    const NetNode& node = net.node(n);
    if (node.alive && node.kind == NodeKind::Intersection && node.edges.empty())
      candidates.push_back({distance(s, node.position), -1, static_cast<std::size_t>(n), node.position});
  }

  Approach approach;
  approach.any_lane = !candidates.empty();
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap(std::greater<Candidate>(),
                                                                                       std::move(candidates));
  if (!heap.empty())
    approach.nearest = heap.top().distance;
  while (!heap.empty())
  {
    const Candidate c = heap.top();
    heap.pop();
    if (grid.segmentClear(s, c.point, clearance) && !crossesNetwork(net, s, c.point))
    {
      approach.found = true;
      approach.best = c;
      return approach;
    }
  }
  return approach;
}

int addStationNode(LaneNetwork& net, const Station& station, int index)
{
  const int n = net.addNode(station.position);
  NetNode& node = net.node(n);
  node.kind = nodeKind(station.kind);
  node.name = station.name;
  node.pallet_type = station.pallet_type;
  node.station_index = index;
  return n;
}

/// Puts the station on the lane it (nearly) lies on; false if that would cost clearance.
bool putOnLane(LaneNetwork& net, const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params,
               const Station& station, int index, const Candidate& c)
{
  const Point2 s = station.position;
  const double clearance = params.clearance();
  int near = -1;
  double best = params.station_on_lane_distance;
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.node(n).alive && distance(net.node(n).position, c.point) <= best)
    {
      best = distance(net.node(n).position, c.point);
      near = n;
    }
  if (near >= 0)
  {
    const NetNode& node = net.node(near);
    if (node.kind != NodeKind::Intersection)
      throw GraphBuildError(plan.source, "station " + station.name,
                            "coincides with station " + node.name + " at " + at(s));
    for (int e : node.edges)
      if (!grid.segmentClear(s, net.pointsFrom(e, near)[1], clearance))
        return false;
    net.moveNode(near, s);
    NetNode& changed = net.node(near);
    changed.kind = nodeKind(station.kind);
    changed.name = station.name;
    changed.pallet_type = station.pallet_type;
    changed.station_index = index;
    return true;
  }
  if (c.edge < 0)
    return false;
  const NetEdge& edge = net.edge(c.edge);
  if (!grid.segmentClear(edge.points[c.segment], s, clearance) ||
      !grid.segmentClear(s, edge.points[c.segment + 1], clearance))
    return false;
  net.splitEdge(c.edge, c.segment, c.point, addStationNode(net, station, index));
  return true;
}

}  // namespace

void attachStations(LaneNetwork& net, const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params)
{
  const double clearance = params.clearance();
  std::map<std::string, int> seen;  // name -> station index
  for (std::size_t index = 0; index < plan.stations.size(); ++index)
  {
    const Station& station = plan.stations[index];
    const std::string subject = "station " + station.name;
    const Point2 s = station.position;
    const auto [previous, fresh] = seen.emplace(station.name, static_cast<int>(index));
    if (!fresh)
      throw GraphBuildError(plan.source, subject,
                            "appears twice (MIF lines " + std::to_string(plan.stations[previous->second].line) +
                              " and " + std::to_string(station.line) + ")");
    int i = 0;
    int j = 0;
    if (!grid.cellOf(s, i, j) || grid.blocked(i, j))
      throw GraphBuildError(plan.source, subject, "lies inside an obstacle or outside every room, at " + at(s));
    const double here = grid.clearanceAt(s);
    if (here < clearance)
      throw GraphBuildError(plan.source, subject,
                            "is too close to a wall or obstacle at " + at(s) + ": clearance " + metres(here, 2) +
                              " m, " + params.footprintName() + " needs " + metres(clearance, 2) + " m (" +
                              metres(clearance - here, 2) + " m more)");
    // Vehicles turn in place at stations: at a loading station with the load they have just lifted, at a truck
    // (with it or without), at a dock where one with a load waits for its truck. The footprint's corners sweep its
    // half-diagonal (the raster understates distances by up to 0.7 of a cell). An empty vehicle at a dock is
    // the lane check's and hall_check's (docks in tight alcoves: its approach is refused with the reason).
    const double turning =
      0.5 * std::hypot(params.footprintLength(), params.footprintWidth()) - 0.7 * grid.resolution();
    if ((station.kind != StationKind::Dock || params.loadWiderThanVehicle()) && here < turning)
      throw GraphBuildError(plan.source, subject,
                            "is too close to a wall or obstacle at " + at(s) + " for " + params.footprintName() +
                              " to turn there: clearance " + metres(here, 2) + " m, turning sweeps " +
                              metres(turning, 2) + " m (" + metres(turning - here, 2) + " m more)");

    const Approach approach = findApproach(net, grid, s, clearance);
    if (!approach.found)
    {
      if (!approach.any_lane)
        throw GraphBuildError(plan.source, subject,
                              "cannot be connected to the lane network (there are no lanes: is the free space too "
                              "narrow for " +
                                params.footprintName() + "?)");
      throw GraphBuildError(plan.source, subject,
                            "cannot be connected to the lane network (nearest lane " + metres(approach.nearest, 1) +
                              " m away, no clear approach)");
    }
    const Candidate& c = approach.best;
    if (c.distance < params.station_on_lane_distance &&
        putOnLane(net, plan, grid, params, station, static_cast<int>(index), c))
      continue;

    // Reuse a node near the attachment point rather than splitting a lane into a stub.
    int target = -1;
    double best = params.attachSnapDistance();
    for (int n = 0; n < net.nodeCount(); ++n)
    {
      const NetNode& node = net.node(n);
      if (!node.alive || node.kind != NodeKind::Intersection)
        continue;
      const double d = distance(node.position, c.point);
      if (d <= best && grid.segmentClear(s, node.position, clearance) && !crossesNetwork(net, s, node.position))
      {
        best = d;
        target = n;
      }
    }
    if (target < 0)
    {
      if (c.edge < 0)
        target = static_cast<int>(c.segment);
      else
      {
        const NetEdge& edge = net.edge(c.edge);
        if (distance(c.point, edge.points.front()) < kAtEnd)
          target = edge.a;
        else if (distance(c.point, edge.points.back()) < kAtEnd)
          target = edge.b;
        else
          target = net.splitEdge(c.edge, c.segment, c.point);
      }
    }
    const int node = addStationNode(net, station, static_cast<int>(index));
    net.addEdge(node, target, {s, net.node(target).position}, true);
  }
}

}  // namespace map_processing
