/// libFuzzer harness of the MIF/MID reader, the floorplan conventions and the lane builder.
/// Input: the MIF text, then optionally a 0x1e byte (ASCII record separator, never in a real
/// map) and the MID text. The documented errors (ParseError, GraphBuildError) are expected
/// answers to bad input; anything else escaping, a sanitizer report or a hang is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "map_processing/mif_reader.h"
#include "map_processing/parse_error.h"
#include "map_processing/well_formed.h"

namespace mp = map_processing;

namespace
{
/// What a built graph promises (lane_graph.h, lane_builder.h): every station is a node, arcs join
/// existing nodes along finite polylines and hold a vehicle at least, and queries do not fail.
void checkGraph(const mp::Floorplan& plan, const mp::LaneGraph& graph)
{
  for (const mp::Station& station : plan.stations)
    if (graph.findStation(station.name) == mp::kNoNode)
      std::abort();
  for (const mp::LaneArc& arc : graph.arcs())
  {
    if (arc.from >= graph.nodes().size() || arc.to >= graph.nodes().size() || arc.capacity < 1 ||
        arc.points.size() < 2 || !std::isfinite(arc.length))
      std::abort();
  }
  if (graph.nodes().empty())
    return;
  // From the first station: each query walks the whole graph, which stays small here.
  const mp::NodeId from = graph.findStation(plan.stations.front().name);
  (void)graph.distancesFrom(from);
  for (const mp::Station& station : plan.stations)
  {
    const mp::GraphPath path = graph.shortestPath(from, graph.findStation(station.name));
    if (!path.empty() && path.nodes.size() != path.arcs.size() + 1)
      std::abort();
  }
  (void)mp::wellFormedReport(graph);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find('\x1e');
  std::istringstream mif(input.substr(0, cut));
  std::istringstream mid(cut == std::string::npos ? std::string() : input.substr(cut + 1));
  try
  {
    const mp::MifFile file = mp::parseMif(mif, "fuzz.mif", cut == std::string::npos ? nullptr : &mid, "fuzz.mid");
    (void)mp::describeObjects(file);
    // Small limits keep every input to milliseconds: the sample maps (50 x 30 m) still build,
    // at a coarsened resolution; bigger ones are refused by the documented errors.
    mp::FloorplanLimits limits;
    limits.max_room_size_m = 200.0;
    const mp::Floorplan plan = mp::floorplanFromMif(file, limits);
    mp::GraphParams params;
    params.max_grid_cells = 40000;
    checkGraph(plan, mp::buildLaneGraph(plan, params));
  }
  catch (const mp::ParseError&)
  {
  }
  catch (const mp::GraphBuildError&)
  {
  }
  return 0;
}
