#include "map_processing/spur.h"

namespace map_processing
{
namespace
{
std::size_t degree(const LaneGraph& graph, NodeId node)
{
  std::size_t lanes = 0;
  for (ArcId a : graph.outArcs(node))
    lanes += graph.arc(a).from != graph.arc(a).to ? 1 : 0;
  return lanes;
}

}  // namespace

std::optional<Spur> spurAt(const LaneGraph& graph, NodeId end)
{
  if (end >= graph.nodes().size() || degree(graph, end) != 1)
    return std::nullopt;
  NodeId previous = kNoNode, here = end;
  double length = 0.0;
  for (std::size_t guard = 0; guard < graph.nodes().size(); ++guard)
  {
    ArcId way = 0;
    std::size_t ways = 0;
    for (ArcId a : graph.outArcs(here))
      if (graph.otherEnd(a, here) != previous)
      {
        way = a;
        ++ways;
      }
    if (ways != 1 || graph.arc(way).oneway)
      return std::nullopt;
    length += graph.arc(way).length;
    previous = here;
    here = graph.otherEnd(way, here);
    if (degree(graph, here) >= 3)
      return Spur{here, length};
    if (degree(graph, here) < 2 || graph.node(here).kind != NodeKind::Intersection)
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace map_processing
