#pragma once
/// Lanes generated from free space: the skeleton of the clearance grid, traced and cleaned.
#include <cstdint>
#include <vector>

#include "map_processing/clearance_grid.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// The lane network of a grid's free space, without stations: the skeleton (thinSkeleton()) of
/// the cells with clearance of at least params.clearance() plus one cell, traced into chains
/// between junctions and ends (traceSkeleton()); dead-end spurs shorter than
/// params.min_spur_length pruned, chains simplified (params.simplify_tolerance) without losing
/// params.clearance(), junctions closer than params.mergeDistance() merged, short loops dropped.
///
/// The extra cell of clearance on the skeleton is what lets every chain, even a diagonal
/// staircase of cells, keep params.clearance() between its cell centres under bilinear
/// interpolation; it costs one cell of usable aisle width on each side.
/// @param excluded if not empty, cells (row-major) left out of the skeleton's free space: the open
/// areas a roadmap covers (open_area_roadmap.h)
LaneNetwork extractLanes(const ClearanceGrid& grid, const GraphParams& params,
                         const std::vector<std::uint8_t>& excluded = {});

}  // namespace map_processing
