// resource_tool: the resources task_scheduler makes of a floorplan (see the package README).
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <iomanip>
#include <iostream>
#include <string>

#include "task_scheduler/resource_well_formed.h"
#include "task_scheduler/route_geometry.h"

using namespace task_scheduler;

namespace
{
constexpr int kBadInput = 2;

void printResources(const PhysicalModel& physical)
{
  const ResourceModel& model = *physical.model;
  const map_processing::LaneGraph& graph = model.graph();
  std::cout << std::fixed << std::setprecision(2);
  for (const Resource& r : model.resources())
  {
    std::cout << r.id << " " << model.describe(r.id);
    if (r.kind == ResourceKind::Arc)
    {
      const map_processing::LaneArc& arc = graph.arc(r.arc);
      std::cout << " length=" << arc.length << " capacity=" << r.capacity
                << " holds=" << physical.holds->hold(arc.id, arc.from) << "," << physical.holds->hold(arc.id, arc.to);
    }
    for (map_processing::NodeId n : r.nodes)
      if (!graph.node(n).name.empty())
        std::cout << " " << graph.node(n).name;
    std::cout << "\n";
  }
}

}  // namespace

int main(int argc, char** argv)
{
  std::string map;
  bool verbose = false;
  map_processing::GraphParams lanes;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--verbose")
      verbose = true;
    else if (arg == "--single-lane")
      lanes.useSingleLanes();
    else if (arg == "-h" || arg == "--help")
    {
      std::cout << "resource_tool MAP.mif [--verbose] [--single-lane]: resource counts, well-formedness, endpoints "
                   "without room of their own, nodes where vehicles may not turn back; --verbose lists every resource; "
                   "--single-lane: the paper's network (one two-way lane per aisle, no roadmap in open areas)\n";
      return 0;
    }
    else if (map.empty())
      map = arg;
    else
    {
      std::cerr << "resource_tool: unexpected argument " << arg << "\n";
      return kBadInput;
    }
  }
  if (map.empty())
  {
    std::cerr << "resource_tool: no map given (resource_tool MAP.mif [--verbose] [--single-lane])\n";
    return kBadInput;
  }
  try
  {
    const map_processing::LaneGraph graph = map_processing::buildLaneGraph(map_processing::readFloorplan(map), lanes);
    const PhysicalModel physical = buildPhysicalModel(graph, ArcSpacing::of(graph.footprint()));
    const ResourceModel& model = *physical.model;
    std::size_t nodes = 0, clusters = 0, arcs = 0;
    for (const Resource& r : model.resources())
      (r.kind == ResourceKind::Arc ? arcs : r.kind == ResourceKind::Cluster ? clusters : nodes) += 1;
    std::cout << "resources=" << model.resources().size() << " nodes=" << nodes << " clusters=" << clusters
              << " arcs=" << arcs << " cramped=" << physical.cramped.size() << "\n";
    const ResourceWellFormedness well_formed = wellFormed(model);
    std::cout << well_formed.line << "\n";
    for (const std::string& detail : well_formed.details)
      std::cout << "  " << detail << "\n";
    for (const CrampedEndpoint& c : physical.cramped)
      std::cout << "cramped: " << c.text << "\n";
    std::string no_turn;
    for (const map_processing::LaneNode& node : graph.nodes())
      if (!physical.mayTurnBack(node.id))
        no_turn += " " + std::to_string(node.id);
    if (!no_turn.empty())
      std::cout << "no_turn_back:" << no_turn << "\n";
    if (verbose)
      printResources(physical);
    return 0;
  }
  catch (const std::exception& e)  // ParseError and GraphBuildError carry file:line or the station
  {
    std::cerr << e.what() << "\n";
  }
  return kBadInput;
}
