#include "task_scheduler/route_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

double ArcSpacing::separation() const
{
  return std::hypot(vehicle_length, vehicle_width) + gap;  // two half-diagonals and the gap
}

namespace
{
/// Shortest distance from p to a polyline.
double distanceTo(Point2 p, const Polyline& line)
{
  if (line.size() == 1)
    return map_processing::distance(p, line.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < line.size(); ++k)
    best = std::min(best, map_processing::distanceToSegment(p, line[k - 1], line[k]));
  return best;
}

Point2 pointAt(const Polyline& line, double s)
{
  const Polyline piece = slice(line, s, s);
  return piece.front();
}

}  // namespace

ArcHolds::ArcHolds(const ResourceModel& model, const ArcSpacing& spacing) : model_(model), spacing_(spacing)
{
  const map_processing::LaneGraph& graph = model.graph();
  const double separation = spacing.separation();
  hold_from_.assign(graph.arcs().size(), separation);
  hold_to_.assign(graph.arcs().size(), separation);
  const auto holdRef = [&](map_processing::ArcId arc, map_processing::NodeId end) -> double&
  { return graph.arc(arc).from == end ? hold_from_[arc] : hold_to_[arc]; };
  // Grows every hold until a vehicle there is clear of the end's nodes, of the arcs inside its
  // cluster, and of the stretch of every other arc of the cluster up to that arc's own hold.
  for (int pass = 0; pass < 50; ++pass)
  {
    bool changed = false;
    for (const map_processing::LaneArc& arc : graph.arcs())
    {
      if (!model.isArc(model.arcResource(arc.id)))
        continue;
      for (map_processing::NodeId end : {arc.from, arc.to})
      {
        const Resource& zone = model.resource(model.nodeResource(end));
        std::vector<Polyline> others;
        for (map_processing::NodeId n : zone.nodes)
        {
          others.push_back({graph.node(n).position});
          for (map_processing::ArcId b : graph.outArcs(n))
          {
            if (b == arc.id)
              continue;
            const Polyline points = oriented(graph.arc(b), n);
            const bool inside = !model.isArc(model.arcResource(b));
            others.push_back(inside ? points : slice(points, 0.0, holdRef(b, n)));
          }
        }
        const Polyline along = oriented(arc, end);
        double& h = holdRef(arc.id, end);
        double s = h;
        const double step = 0.05;
        while (s < arc.length)
        {
          const Point2 p = pointAt(along, s);
          bool clear = true;
          for (const Polyline& other : others)
            clear = clear && distanceTo(p, other) >= separation;
          if (clear)
            break;
          s += step;
        }
        s = std::min(s, arc.length);
        if (s > h + 1e-9)
        {
          h = s;
          changed = true;
        }
      }
    }
    if (!changed)
      break;
  }
  // Queue places, front first: each a separation (straight-line, so also around bends) behind the
  // one ahead, none inside either end's hold.
  queue_forward_.resize(graph.arcs().size());
  queue_backward_.resize(graph.arcs().size());
  for (const map_processing::LaneArc& arc : graph.arcs())
  {
    for (const map_processing::NodeId from : {arc.from, arc.to})
    {
      const map_processing::NodeId to = from == arc.from ? arc.to : arc.from;
      const Polyline along = oriented(arc, from);
      std::vector<double>& places = from == arc.from ? queue_forward_[arc.id] : queue_backward_[arc.id];
      const double first = holdRef(arc.id, from), last = arc.length - holdRef(arc.id, to);
      for (double s = last; s >= first - 1e-9;)
      {
        places.push_back(s);
        const Point2 ahead = pointAt(along, s);
        while (s >= first - 1e-9 && map_processing::distance(pointAt(along, s), ahead) < separation)
          s -= 0.05;
      }
    }
  }
}

const std::vector<double>& ArcHolds::queue(map_processing::ArcId arc, map_processing::NodeId from) const
{
  return model_.graph().arc(arc).from == from ? queue_forward_.at(arc) : queue_backward_.at(arc);
}

double ArcHolds::hold(map_processing::ArcId arc, map_processing::NodeId end) const
{
  return model_.graph().arc(arc).from == end ? hold_from_.at(arc) : hold_to_.at(arc);
}

bool ArcHolds::tooShort(map_processing::ArcId arc) const
{
  return hold_from_.at(arc) + hold_to_.at(arc) > model_.graph().arc(arc).length - 1e-9;
}

std::size_t ArcHolds::slots(map_processing::ArcId arc) const
{
  return std::max<std::size_t>(1, std::min(queue_forward_.at(arc).size(), queue_backward_.at(arc).size()));
}

double ArcHolds::holdPoint(map_processing::ArcId arc, map_processing::NodeId from, std::size_t k) const
{
  const std::vector<double>& places = queue(arc, from);
  if (places.empty())
    return hold(arc, from);
  return places[std::min(k, places.size() - 1)];
}

namespace
{
/// Nodes that must share a resource because lanes come too close away from their nodes: an arc
/// passing a node that is not its end, or two arcs without a common node passing each other,
/// closer than a separation. Their ends become one cluster, whose holds then keep queues clear.
/// The arcs concerned are marked in merge: they lie inside the cluster.
std::vector<std::pair<map_processing::NodeId, map_processing::NodeId>> nearPairs(const map_processing::LaneGraph& graph,
                                                                                 const ArcSpacing& spacing,
                                                                                 std::vector<bool>& merge)
{
  const double separation = spacing.separation();
  std::vector<std::pair<map_processing::NodeId, map_processing::NodeId>> pairs;
  const auto& arcs = graph.arcs();
  for (const map_processing::LaneArc& arc : arcs)
    for (const map_processing::LaneNode& node : graph.nodes())
      if (node.id != arc.from && node.id != arc.to && distanceTo(node.position, arc.points) < separation)
      {
        pairs.emplace_back(arc.from, node.id);
        pairs.emplace_back(arc.to, node.id);
        merge[arc.id] = true;
      }
  for (std::size_t i = 0; i < arcs.size(); ++i)
    for (std::size_t j = i + 1; j < arcs.size(); ++j)
    {
      const map_processing::LaneArc& a = arcs[i];
      const map_processing::LaneArc& b = arcs[j];
      if (a.from == b.from || a.from == b.to || a.to == b.from || a.to == b.to)
        continue;  // meeting at a node: the holds keep them apart
      bool near = false;
      for (std::size_t k = 0; k < a.points.size() && !near; ++k)
        near = distanceTo(a.points[k], b.points) < separation;
      for (std::size_t k = 0; k < b.points.size() && !near; ++k)
        near = distanceTo(b.points[k], a.points) < separation;
      if (near)
      {
        pairs.emplace_back(a.from, b.from);
        pairs.emplace_back(a.from, b.to);
        pairs.emplace_back(a.from, a.to);
        merge[a.id] = merge[b.id] = true;
      }
    }
  return pairs;
}

}  // namespace

PhysicalModel buildPhysicalModel(const map_processing::LaneGraph& graph, const ArcSpacing& spacing)
{
  // Nodes closer than a separation are one resource: vehicles on both would touch. Arcs on which
  // no vehicle can stop clear of both ends join their ends' cluster below.
  const double merge_gap = spacing.separation() - spacing.vehicle_length;
  std::vector<bool> merge(graph.arcs().size(), false);
  const auto merged = [&](const map_processing::LaneArc& arc) { return static_cast<bool>(merge[arc.id]); };
  const std::vector<std::pair<map_processing::NodeId, map_processing::NodeId>> near = nearPairs(graph, spacing, merge);
  PhysicalModel out;
  for (int round = 0; round < 10; ++round)
  {
    out.model = std::make_unique<ResourceModel>(graph, spacing.vehicle_length, merge_gap, merged, near);
    out.holds = std::make_unique<ArcHolds>(*out.model, spacing);
    bool more = false;
    for (const map_processing::LaneArc& arc : graph.arcs())
      if (out.model->isArc(out.model->arcResource(arc.id)) && out.holds->tooShort(arc.id))
        more = merge[arc.id] = true;
    if (!more)
      break;
  }
  // Capacities as room on the floor, resources and holds as computed.
  map_processing::LaneGraph sized;
  for (const map_processing::LaneNode& node : graph.nodes())
    sized.addNode(node.position, node.kind, node.name, node.pallet_type);
  for (const map_processing::LaneArc& arc : graph.arcs())
    sized.addArc(arc.from, arc.to, arc.points,
                 static_cast<std::uint32_t>(std::min<std::size_t>(arc.capacity, out.holds->slots(arc.id))), arc.oneway);
  out.model = std::make_unique<ResourceModel>(std::move(sized), spacing.vehicle_length, merge_gap, merged, near);
  out.holds = std::make_unique<ArcHolds>(*out.model, spacing);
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
