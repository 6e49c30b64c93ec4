#pragma once
/// Lane networks from lanes drawn in the floorplan.
#include "map_processing/clearance_grid.h"
#include "map_processing/floorplan.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// The network of plan.lanes: lanes are split into edges where they cross, where one's end
/// touches another, and where ends meet; points closer than params.lane_snap_tolerance are one
/// node (placed on the lanes' interior where there is one). Lane geometry is kept otherwise.
/// Collinear overlapping lanes are not merged.
/// @throws GraphBuildError naming the lane (its index in plan.lanes) if it has fewer than two
/// distinct points or does not keep params.clearance().
LaneNetwork networkFromLanes(const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params);

}  // namespace map_processing
