#include "task_scheduler/route_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace task_scheduler
{
namespace
{
using map_processing::Point2;
using map_processing::Polyline;

/// Arc points oriented from node `from`.
Polyline oriented(const map_processing::LaneArc& arc, map_processing::NodeId from)
{
  Polyline points = arc.points;
  if (arc.from != from)
    std::reverse(points.begin(), points.end());
  return points;
}

void append(Polyline& line, const Polyline& more)
{
  for (const Point2& p : more)
    if (line.empty() || map_processing::distance(line.back(), p) > 1e-9)
      line.push_back(p);
}

}  // namespace

Polyline slice(const Polyline& line, double from, double to)
{
  Polyline out;
  if (line.empty())
    return out;
  const double total = map_processing::polylineLength(line);
  from = std::clamp(from, 0.0, total);
  to = std::clamp(to, from, total);
  double walked = 0.0;
  const auto pointAt = [&](std::size_t k, double s)
  {
    const double seg = map_processing::distance(line[k - 1], line[k]);
    const double t = seg > 0 ? (s - walked) / seg : 0.0;
    return line[k - 1] + t * (line[k] - line[k - 1]);
  };
  if (line.size() == 1)
    return {line.front()};
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    const double seg = map_processing::distance(line[k - 1], line[k]);
    const double end = walked + seg;
    if (out.empty() && from <= end + 1e-12)
      out.push_back(pointAt(k, from));
    if (!out.empty())
    {
      if (to <= end + 1e-12)
      {
        append(out, {pointAt(k, to)});
        return out;
      }
      append(out, {line[k]});
    }
    walked = end;
  }
  return out;
}

double ArcSpacing::holdPoint(double length, std::size_t k) const
{
  return std::max(zone(), length - zone() - static_cast<double>(k) * spacing());
}

std::size_t ArcSpacing::slots(double length) const
{
  if (length < 2.0 * zone())
    return 1;  // too short to stop between the zones: it holds one vehicle, driving through
  return 1 + static_cast<std::size_t>(std::floor((length - 2.0 * zone()) / spacing() + 1e-9));
}

map_processing::LaneGraph withPhysicalCapacities(const map_processing::LaneGraph& graph, const ArcSpacing& spacing)
{
  map_processing::LaneGraph out;
  for (const map_processing::LaneNode& node : graph.nodes())
    out.addNode(node.position, node.kind, node.name, node.pallet_type);
  for (const map_processing::LaneArc& arc : graph.arcs())
    out.addArc(arc.from, arc.to, arc.points,
               static_cast<std::uint32_t>(std::min<std::size_t>(arc.capacity, spacing.slots(arc.length))), arc.oneway);
  return out;
}

std::vector<StageGeometry> routeGeometry(const ResourceModel& model, const map_processing::GraphPath& path)
{
  const StagedRoute staged = model.stages(path);
  const map_processing::LaneGraph& graph = model.graph();
  std::vector<StageGeometry> out;
  // Walk the path: node k, then arc k (node k -> node k+1); each piece belongs to one stage.
  const auto piece = [&](const Stage& s, map_processing::NodeId entry, map_processing::NodeId exit, const Polyline& pts)
  {
    if (out.empty() || out.back().stage != s)
      out.push_back({s, entry, exit, {}, 0.0, {}, {}});
    StageGeometry& g = out.back();
    g.exit = exit;
    append(g.points, pts);
    if (s.direction == Direction::None && (g.nodes.empty() || g.nodes.back() != exit))
    {
      g.nodes.push_back(exit);
      g.node_s.push_back(map_processing::polylineLength(g.points));
    }
  };
  for (std::size_t k = 0; k < path.nodes.size(); ++k)
  {
    const map_processing::NodeId node = path.nodes[k];
    piece({model.nodeResource(node), Direction::None}, node, node, {graph.node(node).position});
    if (k < path.arcs.size())
    {
      const map_processing::LaneArc& arc = graph.arc(path.arcs[k]);
      piece(model.arcStage(arc.id, node), node, path.nodes[k + 1], oriented(arc, node));
    }
  }
  for (StageGeometry& g : out)
    g.length = map_processing::polylineLength(g.points);
  if (out.size() != staged.stages.size())
    throw std::logic_error("route geometry: " + std::to_string(out.size()) + " stages, the model has " +
                           std::to_string(staged.stages.size()));
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].stage != staged.stages[i])
      throw std::logic_error("route geometry: stage " + std::to_string(i) + " differs from the model's");
  return out;
}

}  // namespace task_scheduler
