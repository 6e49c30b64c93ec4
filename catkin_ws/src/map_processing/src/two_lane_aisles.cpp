#include "map_processing/two_lane_aisles.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace map_processing
{
namespace
{
/// Left unit normal of the direction a -> b (a != b).
Point2 leftNormal(Point2 a, Point2 b)
{
  const Point2 d = b - a;
  const double length = norm(d);
  return {-d.y / length, d.x / length};
}

/// The point at arclength s along line (clamped to its ends).
Point2 pointAt(const Polyline& line, double s)
{
  double walked = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    const double step = distance(line[k - 1], line[k]);
    if (walked + step >= s && step > 0.0)
      return line[k - 1] + ((s - walked) / step) * (line[k] - line[k - 1]);
    walked += step;
  }
  return line.back();
}

/// The piece of line between arclengths from and to (0 <= from < to <= length), ends included.
Polyline slice(const Polyline& line, double from, double to)
{
  Polyline piece{pointAt(line, from)};
  double walked = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    walked += distance(line[k - 1], line[k]);
    if (walked > from && walked < to)
      piece.push_back(line[k]);
  }
  piece.push_back(pointAt(line, to));
  return piece;
}

/// Consecutive points closer than a millimetre are one (a skeleton lane can have such).
Polyline withoutRepeats(const Polyline& line)
{
  Polyline out;
  for (const Point2& p : line)
    if (out.empty() || distance(out.back(), p) > 1e-3)
      out.push_back(p);
  if (out.size() == 1 && line.size() > 1)
    out.push_back(line.back());
  return out;
}

/// Whether, where the lane leaves the centre line, it keeps a vehicle's clearance whatever the headings
/// (hypot(length, width) + margin) and half a vehicle's length from every station it does not lead to. On
/// the centre line it is the single lane, which the stations were attached to; off it, a vehicle swerving
/// towards a dock of a row along the aisle (0.8 m off the lane) would sweep the footprint of one parked
/// there, and the dock would have to share the junction's resource.
/// A station node and where it is.
struct StationNode
{
  int node;
  Point2 position;
};

bool clearOfStations(const std::vector<StationNode>& stations, const Polyline& lane, const Polyline& centre, int a,
                     int b, const GraphParams& params)
{
  const double needed = params.defaultLaneSeparation() + 0.5 * params.footprintLength();
  for (std::size_t k = 1; k < lane.size(); ++k)
  {
    const int samples = std::max(1, static_cast<int>(std::ceil(distance(lane[k - 1], lane[k]) / 0.05)));
    for (int i = 0; i <= samples; ++i)
    {
      const Point2 p = lane[k - 1] + (static_cast<double>(i) / samples) * (lane[k] - lane[k - 1]);
      if (distanceToPolyline(p, centre) < 0.01)
        continue;
      for (const StationNode& station : stations)
        if (station.node != a && station.node != b && distance(p, station.position) < needed)
          return false;
    }
  }
  return true;
}

bool clearAlong(const Polyline& line, const ClearanceGrid& grid, double clearance)
{
  for (std::size_t k = 1; k < line.size(); ++k)
    if (!grid.segmentClear(line[k - 1], line[k], clearance))
      return false;
  return true;
}

/// A lane is a dead end when one of its ends has no other lane: the vehicle that drives in turns
/// back there, so both directions must use the same lane.
bool deadEnd(const LaneNetwork& net, const NetEdge& edge)
{
  return net.degree(edge.a) < 2 || net.degree(edge.b) < 2;
}

}  // namespace

Polyline offsetPolyline(const Polyline& raw, double offset)
{
  Polyline line = withoutRepeats(raw);
  if (line.size() < 2 || distance(line[0], line[1]) < 1e-9)
    return {};
  for (;;)
  {
    Polyline out;
    out.push_back(line.front() + offset * leftNormal(line[0], line[1]));
    for (std::size_t k = 1; k + 1 < line.size(); ++k)
    {
      const Point2 n1 = leftNormal(line[k - 1], line[k]);
      const Point2 n2 = leftNormal(line[k], line[k + 1]);
      const double cosine = dot(n1, n2);
      if (cosine < -1e-9)
        return {};  // a corner of more than 90 degrees: its mitre would reach too far
      // The mitre: where the two shifted segments meet.
      out.push_back(line[k] + (offset / (1.0 + cosine)) * (n1 + n2));
    }
    const std::size_t last = line.size() - 1;
    out.push_back(line[last] + offset * leftNormal(line[last - 1], line[last]));
    // A segment shorter than the mitres at its ends comes out reversed on the inner side of a bend (a
    // skeleton's rounded corner, shifted by more than its radius): cut the corner there and try again.
    std::size_t reversed = 0;
    for (std::size_t k = 1; k < out.size() && reversed == 0; ++k)
      if (dot(out[k] - out[k - 1], line[k] - line[k - 1]) <= 0.0)
        reversed = k;
    if (reversed == 0)
      return out;
    if (line.size() <= 2)
      return {};
    line.erase(line.begin() + static_cast<std::ptrdiff_t>(reversed + 1 < line.size() ? reversed : reversed - 1));
  }
}

namespace
{
/// The lane leaving `from` by edge e, `half` to the right of the centre line, or empty if it does not
/// keep the clearance or is too short.
Polyline shiftedLane(const LaneNetwork& net, int e, int from, double half, const ClearanceGrid& grid,
                     const std::vector<StationNode>& stations, const GraphParams& params)
{
  const int to = net.otherEnd(e, from);
  // A vehicle's length straight along the centre line at each end: vehicles enter and leave the junction
  // as on a single lane. A path follower cuts corners, and coming in from the side of the aisle it would cut
  // into the alcove of a dock or station whose spur leaves the junction on that side.
  const double straight = params.footprintLength();
  // Then away from the centre line at 30 degrees: a gentle swerve that needs no turn in place.
  const double transition = half * std::sqrt(3.0);
  const Polyline centre = net.pointsFrom(e, from);
  const Polyline shifted = offsetPolyline(centre, -half);
  const double length = polylineLength(shifted), centre_length = polylineLength(centre);
  // Between the transitions, room for two vehicles one behind the other: a shorter pair of lanes
  // would be all transition, and the junctions' holds would cover it.
  const double ends = straight + transition;
  if (shifted.empty() || std::min(length, centre_length) < 2.0 * (ends + params.footprintLength() + params.vehicle_gap))
    return {};
  Polyline lane{net.node(from).position, pointAt(centre, straight)};
  const Polyline middle = slice(shifted, ends, length - ends);
  lane.insert(lane.end(), middle.begin(), middle.end());
  lane.push_back(pointAt(centre, centre_length - straight));
  lane.push_back(net.node(to).position);
  const bool fits = clearAlong(lane, grid, params.twoLaneWallClearance()) && !net.crosses(lane, e) &&
                    clearOfStations(stations, lane, centre, from, to, params);
  return fits ? lane : Polyline{};
}

}  // namespace

int splitTwoLaneAisles(LaneNetwork& net, const ClearanceGrid& grid, const GraphParams& params)
{
  // Each lane as far out as fits, up to half the comfortable separation, in centimetre steps: a
  // skeleton lane is rarely on the exact centre of its aisle, nor the raster on the exact walls.
  const double widest = 0.5 * std::max(params.laneSeparation(), params.defaultLaneSeparation());
  const double narrowest = 0.5 * params.laneSeparation();
  // Splitting adds no station: the list is the same for every lane tried.
  std::vector<StationNode> stations;
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.node(n).alive && net.node(n).kind != NodeKind::Intersection)
      stations.push_back({n, net.node(n).position});
  int split = 0;
  const int count = net.edgeCount();
  for (int e = 0; e < count; ++e)
  {
    const NetEdge edge = net.edge(e);
    if (!edge.alive || edge.oneway || edge.a == edge.b || deadEnd(net, edge))
      continue;
    Polyline lanes[2];
    const int from[2] = {edge.a, edge.b};
    for (int side = 0; side < 2; ++side)
      for (double half = widest; half >= narrowest - 1e-9 && lanes[side].empty(); half -= 0.01)
        lanes[side] = shiftedLane(net, e, from[side], half, grid, stations, params);
    if (lanes[0].empty() || lanes[1].empty())
      continue;
    net.removeEdge(e);
    net.edge(net.addEdge(edge.a, edge.b, std::move(lanes[0]))).oneway = true;
    net.edge(net.addEdge(edge.b, edge.a, std::move(lanes[1]))).oneway = true;
    ++split;
  }
  return split;
}

}  // namespace map_processing
