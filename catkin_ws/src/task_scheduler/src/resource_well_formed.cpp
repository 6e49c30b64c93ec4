#include "task_scheduler/resource_well_formed.h"

#include "map_processing/well_formed.h"

namespace task_scheduler
{
ResourceWellFormedness wellFormed(const ResourceModel& model)
{
  const map_processing::LaneGraph& graph = model.graph();
  map_processing::EndpointGraph resources;
  resources.next.resize(model.resources().size());
  const auto link = [&](ResourceId a, ResourceId b)
  {
    if (a != b)
      resources.next[a].push_back(b);
  };
  for (const map_processing::LaneNode& node : graph.nodes())
    for (map_processing::ArcId arc : graph.outArcs(node.id))
    {
      const ResourceId here = model.nodeResource(node.id), along = model.arcResource(arc);
      const ResourceId there = model.nodeResource(graph.otherEnd(arc, node.id));
      if (model.isArc(along))
      {
        link(here, along);
        link(along, there);
      }
      else
        link(here, there);
    }
  std::vector<map_processing::NodeId> endpoints;
  for (const map_processing::LaneNode& node : graph.nodes())
    if (map_processing::isEndpoint(node))
    {
      endpoints.push_back(node.id);
      resources.endpoint_vertex.push_back(model.nodeResource(node.id));
    }
  const map_processing::WellFormedness result = map_processing::checkWellFormed(resources);
  const map_processing::WellFormedReport report =
    map_processing::describe(result, [&](std::size_t e) { return graph.node(endpoints[e]).name; });
  ResourceWellFormedness out;
  out.well_formed = result.wellFormed();
  for (std::size_t e : result.offenders)
    out.offenders.push_back(endpoints[e]);
  out.line = report.line;
  out.details = report.details;
  return out;
}

}  // namespace task_scheduler
