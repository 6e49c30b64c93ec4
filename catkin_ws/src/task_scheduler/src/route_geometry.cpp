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
Point2 pointAt(const Polyline& line, double s)
{
  const Polyline piece = slice(line, s, s);
  return piece.front();
}

}  // namespace

ArcHolds::ArcHolds(const ResourceModel& model, const ArcSpacing& spacing) : model_(model), spacing_(spacing)
{
  const ResourcePartition partition = model.partition();
  ZoneLayout layout = layoutZones(model.graph(), spacing, &partition);
  hold_from_ = std::move(layout.hold_from);
  hold_to_ = std::move(layout.hold_to);
  placeQueues();
}

ArcHolds::ArcHolds(const ResourceModel& model, const ArcSpacing& spacing, std::vector<double> hold_from,
                   std::vector<double> hold_to)
  : model_(model), spacing_(spacing), hold_from_(std::move(hold_from)), hold_to_(std::move(hold_to))
{
  if (hold_from_.size() != model.graph().arcs().size() || hold_to_.size() != model.graph().arcs().size())
    throw std::invalid_argument("ArcHolds: need one hold per arc at each end");
  placeQueues();
}

void ArcHolds::placeQueues()
{
  const map_processing::LaneGraph& graph = model_.graph();
  const double separation = spacing_.separation();
  // Queue places, front first: each a separation (straight-line, so also around bends) behind the one ahead,
  // none inside either end's hold. A vehicle turns in place at a sharp bend of the lane, where a follower
  // neither sees it (the bumper looks straight ahead) nor, on the ODE vehicles, has a bumper at all: no place
  // is within a separation of a bend, and beyond a bend (between it and the front) there is one place only, so
  // that no two vehicles are sent round the same bend together. The section the vehicles enter by holds a
  // queue as a straight arc does; when the front one leaves, each moves up by one section at most.
  queue_forward_.assign(graph.arcs().size(), {});
  queue_backward_.assign(graph.arcs().size(), {});
  for (const map_processing::LaneArc& arc : graph.arcs())
  {
    for (const map_processing::NodeId from : {arc.from, arc.to})
    {
      const map_processing::NodeId to = from == arc.from ? arc.to : arc.from;
      const Polyline along = oriented(arc, from);
      const std::vector<double> bends = sharpBends(along);
      std::vector<Point2> corners;  // where the bends are, found once per arc and direction
      for (double b : bends)
        corners.push_back(pointAt(along, b));
      std::vector<double>& places = from == arc.from ? queue_forward_[arc.id] : queue_backward_[arc.id];
      const double first = hold(arc.id, from), last = arc.length - hold(arc.id, to);
      std::size_t section_taken = bends.size() + 1;  // the section of the last place kept
      for (double s = last; s >= first - 1e-9;)
      {
        const Point2 here = pointAt(along, s);
        const bool near_bend =
          std::any_of(corners.begin(), corners.end(),
                      [&](Point2 corner) { return map_processing::distance(corner, here) < separation; });
        const auto section =
          static_cast<std::size_t>(std::count_if(bends.begin(), bends.end(), [&](double b) { return b < s; }));
        if (near_bend || (section > 0 && section == section_taken))
        {
          s -= 0.05;
          continue;
        }
        places.push_back(s);
        section_taken = section;
        while (s >= first - 1e-9 && map_processing::distance(pointAt(along, s), here) < separation)
          s -= 0.05;
      }
    }
  }
}

std::vector<double> ArcHolds::sharpBends(const Polyline& line)
{
  const double limit = std::cos(M_PI / 4.0) - 1e-9;  // the simulators' bumper: within 45 degrees
  std::vector<double> out;
  double walked = 0.0;
  Point2 previous{0.0, 0.0};
  bool have_previous = false;
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    const double length = map_processing::distance(line[k - 1], line[k]);
    if (length <= 1e-9)
      continue;
    const Point2 direction = (1.0 / length) * (line[k] - line[k - 1]);
    if (have_previous && map_processing::dot(previous, direction) < limit)
      out.push_back(walked);
    previous = direction;
    have_previous = true;
    walked += length;
  }
  return out;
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

PhysicalModel buildPhysicalModel(const map_processing::LaneGraph& graph, const ArcSpacing& spacing)
{
  ZoneLayout layout = layoutZones(graph, spacing);
  // Capacities as room on the floor between the holds.
  const ResourceModel unsized(graph, layout.partition);
  const ArcHolds room(unsized, spacing, layout.hold_from, layout.hold_to);
  map_processing::LaneGraph sized;
  for (const map_processing::LaneNode& node : graph.nodes())
    sized.addNode(node.position, node.kind, node.name, node.pallet_type);
  for (const map_processing::LaneArc& arc : graph.arcs())
    sized.addArc(arc.from, arc.to, arc.points,
                 static_cast<std::uint32_t>(std::min<std::size_t>(arc.capacity, room.slots(arc.id))), arc.oneway);
  PhysicalModel out;
  out.model = std::make_unique<ResourceModel>(std::move(sized), layout.partition);
  out.holds = std::make_unique<ArcHolds>(*out.model, spacing, std::move(layout.hold_from), std::move(layout.hold_to));
  out.turn_back = std::move(layout.turn_back);
  out.cramped = std::move(layout.cramped);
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
    // An endpoint's spur stage runs on to its junction, which is not one of its nodes.
    if (s.direction == Direction::None && (g.nodes.empty() || g.nodes.back() != exit) &&
        model.nodeResource(exit) == s.resource)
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
