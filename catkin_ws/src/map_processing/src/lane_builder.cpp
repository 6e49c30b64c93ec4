#include "map_processing/lane_builder.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "map_processing/explicit_lanes.h"
#include "map_processing/lane_extraction.h"
#include "map_processing/lane_network.h"
#include "map_processing/network_cleanup.h"
#include "map_processing/open_area_roadmap.h"
#include "map_processing/station_attachment.h"
#include "map_processing/two_lane_aisles.h"

namespace map_processing
{
namespace
{
std::string fixed(double value, int precision)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

/// The resolution to rasterise at: params.resolution unless the grid would exceed
/// params.max_grid_cells, then the finest (to the millimetre) that fits.
double chooseResolution(const Floorplan& plan, const GraphParams& params, std::vector<std::string>& warnings)
{
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = min_x;
  double max_x = -min_x;
  double max_y = -min_x;
  for (const Polygon& room : plan.rooms)
    for (const Point2& p : room)
    {
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
  if (!(min_x <= max_x && min_y <= max_y) || !std::isfinite(max_x - min_x) || !std::isfinite(max_y - min_y))
    throw GraphBuildError(plan.source, "floorplan", "has no room with finite coordinates: nothing is free space");
  auto cells = [&](double resolution)
  { return (std::ceil((max_x - min_x) / resolution) + 4.0) * (std::ceil((max_y - min_y) / resolution) + 4.0); };
  const double limit = static_cast<double>(params.max_grid_cells);
  double resolution = params.resolution;
  if (cells(resolution) <= limit)
    return resolution;
  resolution = std::max(resolution, std::sqrt((max_x - min_x) * (max_y - min_y) / limit));
  resolution = std::ceil(resolution * 1000.0) / 1000.0;
  // Coarsening stops at half the clearance, so this takes at most about clearance / 2 mm steps,
  // whatever the map's size (a 1e300 m room used to make it spin for ever: 1e296 + 0.001 == 1e296).
  while (resolution <= 0.5 * params.clearance() && cells(resolution) > limit)
    resolution += 0.001;
  if (resolution > 0.5 * params.clearance())
    throw GraphBuildError(plan.source, "floorplan",
                          "is too large: " + fixed(max_x - min_x, 0) + " x " + fixed(max_y - min_y, 0) +
                            " m would need a resolution coarser than half the clearance (" +
                            fixed(0.5 * params.clearance(), 3) + " m) to stay within max_grid_cells (" +
                            std::to_string(params.max_grid_cells) + ")");
  warnings.push_back("resolution coarsened from " + fixed(params.resolution, 3) + " m to " + fixed(resolution, 3) +
                     " m: the map would need " + fixed(cells(params.resolution), 0) + " cells, max_grid_cells is " +
                     std::to_string(params.max_grid_cells));
  return resolution;
}

/// Self-check of the promise that every point of every arc keeps the clearance, sampled finer
/// than the builder's own checks. A failure is a bug, not bad input.
void verifyClearance(const LaneGraph& graph, const ClearanceGrid& grid, double clearance)
{
  const double step = grid.resolution() / 8.0;
  for (const LaneArc& arc : graph.arcs())
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const Point2 a = arc.points[k - 1];
      const Point2 b = arc.points[k];
      const int samples = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
      for (int s = 0; s <= samples; ++s)
      {
        const Point2 p = a + (static_cast<double>(s) / samples) * (b - a);
        if (grid.clearanceAt(p) < clearance - 1e-6)
          throw std::logic_error("buildLaneGraph: arc " + std::to_string(arc.id) + " passes (" + fixed(p.x, 3) + ", " +
                                 fixed(p.y, 3) + ") with clearance " + fixed(grid.clearanceAt(p), 3) + " < " +
                                 fixed(clearance, 3));
      }
    }
}

/// "lane graph has 2 connected components: {Dock-1, Loading-A} {Truck-3}".
std::string describeComponents(const LaneNetwork& net, int count)
{
  const std::vector<int> label = net.componentLabels();
  std::vector<std::vector<std::string>> names(count);
  for (int n = 0; n < net.nodeCount(); ++n)
    if (net.node(n).alive && net.node(n).kind != NodeKind::Intersection)
      names[label[n]].push_back(net.node(n).name);
  std::string text = "lane graph has " + std::to_string(count) + " connected components:";
  for (const std::vector<std::string>& component : names)
  {
    text += " {";
    for (std::size_t k = 0; k < component.size(); ++k)
      text += (k ? ", " : "") + component[k];
    text += component.empty() ? "no station}" : "}";
  }
  return text;
}

LaneBuildResult buildFor(const Floorplan& plan, const GraphParams& params)
{
  const std::string problem = params.validate();
  if (!problem.empty())
    throw GraphBuildError(plan.source, "parameters", "are invalid: " + problem);
  if (plan.rooms.empty())
    throw GraphBuildError(plan.source, "floorplan", "has no room: nothing is free space");

  LaneBuildResult result;
  GraphParams effective = params;
  effective.resolution = chooseResolution(plan, params, result.warnings);
  result.resolution = effective.resolution;
  try
  {
    result.grid = ClearanceGrid(plan, effective.resolution, params.max_grid_cells);
  }
  catch (const std::invalid_argument& error)
  {
    throw GraphBuildError(plan.source, "floorplan", std::string("cannot be rasterised: ") + error.what());
  }
  const ClearanceGrid& grid = result.grid;

  const bool generated = plan.lanes.empty();
  // Open areas get a lattice of lanes; the skeleton keeps to the rest (aisles, corridors) and its dead ends
  // at an open area are joined to the lattice.
  const std::vector<std::uint8_t> open =
    generated && effective.open_area_roadmaps ? openAreaCells(grid, effective) : std::vector<std::uint8_t>();
  LaneNetwork net = generated ? extractLanes(grid, effective, open) : networkFromLanes(plan, grid, effective);
  if (!open.empty())
    addOpenAreaRoadmap(net, grid, open, effective);
  attachStations(net, plan, grid, effective);
  if (generated && effective.prune_dead_ends)
    removeDeadEnds(net);
  // A node where just two lanes meet (a drawn lane's joint, the end a station's approach
  // continues) is no crossing: one resource fewer for the supervisor, and no behaviour lost.
  suppressDegreeTwoNodes(net, false);
  if (generated)
  {
    simplifyEdges(net, grid, effective.simplify_tolerance, effective.clearance(), 0.5 * effective.mergeDistance());
    if (effective.prune_dead_ends)
      dropComponentsWithoutStations(net);
  }
  splitLoops(net);
  // Last, on the finished network: the lanes that stay single (dead ends, narrow or short ones) and
  // the junctions where the two lanes of an aisle meet are already where they will be.
  if (generated && effective.two_lane_aisles)
    splitTwoLaneAisles(net, grid, effective);

  result.graph = net.toLaneGraph(effective);
  verifyClearance(result.graph, grid, effective.clearance());
  result.components = result.graph.components();
  if (result.components > 1)
    result.warnings.push_back(describeComponents(net, result.components));
  return result;
}

/// What a map too tight for the load is told: the same hall fits the empty vehicle (empty: params without the load),
/// and how much more clearance the load needs.
std::string tooTightForTheLoad(const GraphParams& params, const GraphParams& empty)
{
  return "; the empty vehicle fits, but the lanes must keep " + fixed(params.clearance(), 2) +
         " m from walls and obstacles for its " + fixed(params.load_length, 2) + " x " + fixed(params.load_width, 2) +
         " m load, " + fixed(params.clearance() - empty.clearance(), 2) +
         " m more than for the vehicle alone: the map is too tight for the load there";
}

}  // namespace

LaneBuildResult buildLaneGraphWithGrid(const Floorplan& plan, const GraphParams& params)
{
  if (!params.loadWiderThanVehicle())
    return buildFor(plan, params);
  // A load wider than the vehicle narrows every passage. Where that breaks the hall, say that the load is the
  // cause (the hall without it is built once more to tell), instead of leaving a user to guess from a station
  // that cannot be connected.
  GraphParams empty = params;
  empty.load_length = empty.load_width = 0.0;
  LaneBuildResult result;
  try
  {
    result = buildFor(plan, params);
  }
  catch (const GraphBuildError& error)
  {
    if (error.subject() == "parameters")
      throw;
    try
    {
      buildFor(plan, empty);
    }
    catch (const GraphBuildError& without)
    {
      if (without.subject() == error.subject())
        throw error;  // broken for the vehicle too: the load is not what is wrong
    }
    throw GraphBuildError(error.source(), error.subject(), error.problem() + tooTightForTheLoad(params, empty));
  }
  if (result.components > 1 && buildFor(plan, empty).components < result.components)
    result.warnings.back() += tooTightForTheLoad(params, empty);
  return result;
}

LaneGraph buildLaneGraph(const Floorplan& plan, const GraphParams& params)
{
  return buildLaneGraphWithGrid(plan, params).graph;
}

}  // namespace map_processing
