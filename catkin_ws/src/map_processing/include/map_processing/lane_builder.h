#pragma once
/// Lane-graph generation: from a floorplan to the graph all AGV planning runs on.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "map_processing/clearance_grid.h"
#include "map_processing/floorplan.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_graph.h"

namespace map_processing
{
/// The floorplan cannot give a usable lane graph. what() is "<source>: <subject> <problem>", e.g.
/// "vmac2011.mif: station Loading-B cannot be connected to the lane network (nearest lane 3.2 m
/// away, no clear approach)".
class GraphBuildError : public std::runtime_error
{
public:
  /// @param source  the floorplan's source (file name); "<floorplan>" if empty
  /// @param subject what is at fault: "station Loading-B", "lane 3", "parameters", "floorplan"
  /// @param problem what is wrong with it
  GraphBuildError(const std::string& source, const std::string& subject, const std::string& problem)
    : std::runtime_error((source.empty() ? std::string("<floorplan>") : source) + ": " + subject + " " + problem),
      source_(source),
      subject_(subject),
      problem_(problem)
  {
  }
  /// The floorplan's source.
  const std::string& source() const { return source_; }
  /// What is at fault, e.g. "station Loading-B".
  const std::string& subject() const { return subject_; }
  /// What is wrong with it.
  const std::string& problem() const { return problem_; }

private:
  std::string source_;
  std::string subject_;
  std::string problem_;
};

/// Everything one build produces, for tools that show more than the graph.
struct LaneBuildResult
{
  LaneGraph graph;
  ClearanceGrid grid;                 ///< the free space the graph was built on (publishable as an OccupancyGrid)
  double resolution = 0.0;            ///< of grid; coarser than GraphParams::resolution only if the map was too large
  int components = 0;                 ///< connected components of graph (1 for a sane floorplan)
  std::vector<std::string> warnings;  ///< e.g. coarsened resolution, several components and their stations
};

/// Builds the lane graph of a floorplan.
///
/// Free space: inside a room, outside every obstacle and wall line, at least params.clearance()
/// from every blocked cell. Without explicit lanes, lanes follow the free space's skeleton
/// (spurs pruned, near junctions merged, polylines simplified within the clearance); explicit
/// lanes are split at crossings and shared endpoints instead (their geometry kept). Every station
/// is then attached by a straight approach arc to the nearest network point it sees with
/// clearance. Intersections where only two arcs meet are then joined away, whichever the lanes.
///
/// Several connected components are reported (LaneBuildResult::components, warnings), not
/// thrown: a station in a sealed room gets the lanes of its room, as a component of its own.
/// Generated components without any station, and dead ends leading to none, are dropped
/// (GraphParams::prune_dead_ends).
///
/// @throws GraphBuildError naming the station, lane or parameter at fault.
LaneBuildResult buildLaneGraphWithGrid(const Floorplan& plan, const GraphParams& params);

/// buildLaneGraphWithGrid(plan, params).graph.
/// @throws GraphBuildError naming the station, lane or parameter at fault.
LaneGraph buildLaneGraph(const Floorplan& plan, const GraphParams& params);

/// Vehicles an arc of this length holds: max(1, floor(length / (vehicle_length + vehicle_gap))).
std::uint32_t arcCapacity(double length, const GraphParams& params);

}  // namespace map_processing
