// Start poses of the fleet on the lane graph: the docks first, then free intersections and points along the lanes.
#include <cmath>
#include <stdexcept>
#include <string>

#include "ode_simulator/world.h"

namespace ode_simulator
{
namespace
{
using map_processing::Point2;

/// Heading along arc a when leaving node n.
double headingFrom(const map_processing::LaneGraph& graph, map_processing::ArcId a, map_processing::NodeId n)
{
  const map_processing::LaneArc& arc = graph.arc(a);
  if (arc.points.size() < 2)
    return 0.0;
  const Point2 d = arc.from == n ? arc.points[1] - arc.points[0]
                                 : arc.points[arc.points.size() - 2] - arc.points[arc.points.size() - 1];
  return std::atan2(d.y, d.x);
}

}  // namespace

std::vector<Pose2> startPoses(const map_processing::LaneGraph& graph, std::size_t count, double spacing)
{
  std::vector<Pose2> starts;
  const std::vector<map_processing::NodeId> docks = graph.stations(map_processing::NodeKind::Dock);
  if (count == 0)
    count = docks.size();
  auto free = [&](Point2 p)
  {
    for (const Pose2& s : starts)
      if (std::hypot(s.x - p.x, s.y - p.y) < spacing)
        return false;
    for (const map_processing::LaneNode& n : graph.nodes())
      if (n.kind != map_processing::NodeKind::Intersection && map_processing::distance(n.position, p) < spacing)
        return false;  // keep stations reachable
    return true;
  };
  for (std::size_t i = 0; i < docks.size() && starts.size() < count; ++i)
  {
    const map_processing::LaneNode& dock = graph.node(docks[i]);
    const auto& out = graph.outArcs(docks[i]);
    starts.push_back({dock.position.x, dock.position.y, out.empty() ? 0.0 : headingFrom(graph, out.front(), dock.id)});
  }
  // Extra vehicles: intersections first, then points along the lanes every spacing metres.
  for (const map_processing::LaneNode& n : graph.nodes())
    if (starts.size() < count && n.kind == map_processing::NodeKind::Intersection && free(n.position) &&
        !graph.outArcs(n.id).empty())
      starts.push_back({n.position.x, n.position.y, headingFrom(graph, graph.outArcs(n.id).front(), n.id)});
  for (const map_processing::LaneArc& arc : graph.arcs())
    for (std::size_t i = 0; i + 1 < arc.points.size() && starts.size() < count; ++i)
    {
      const Point2 a = arc.points[i], d = arc.points[i + 1] - a;
      const double length = map_processing::norm(d);
      for (double s = 0.5 * spacing; s < length && starts.size() < count; s += spacing)
      {
        const Point2 p = a + (s / length) * d;
        if (free(p))
          starts.push_back({p.x, p.y, std::atan2(d.y, d.x)});
      }
    }
  if (starts.size() < count)
    throw std::invalid_argument("ode_simulator: room for only " + std::to_string(starts.size()) + " of " +
                                std::to_string(count) + " vehicles on the lane graph");
  return starts;
}

}  // namespace ode_simulator
