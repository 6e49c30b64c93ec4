#pragma once
/// Open areas (staging floors, a room with nothing in it) as a grid of lanes rather than the one
/// ring or star the skeleton gives them, so that vehicles can cross them side by side.
#include <cstdint>
#include <vector>

#include "map_processing/clearance_grid.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// Per cell of grid (row-major): whether it lies in an open area, within 1.5 x params.open_area_clearance
/// of a cell whose clearance is at least that (inside a free disc of that radius, or in a corner between
/// such discs and the walls), and keeps the vehicle's clearance. Empty areas are all false. Generated lanes leave these
/// cells to the roadmap.
std::vector<std::uint8_t> openAreaCells(const ClearanceGrid& grid, const GraphParams& params);

/// Adds the roadmap of the open cells to net: nodes on a square lattice of params.roadmap_pitch
/// where the open cells are and a vehicle parked at a station along a wall fits beside it
/// (params.clearance() + params.defaultLaneSeparation() from walls and obstacles), two-way lanes between lattice
/// neighbours whose segment keeps the clearance, and a straight lane from every dead end of net that ends at the open
/// area to the nearest lattice node it reaches without crossing a lane. Lattice nodes joined to nothing are left out.
/// @return the number of lattice nodes added.
int addOpenAreaRoadmap(LaneNetwork& net, const ClearanceGrid& grid, const std::vector<std::uint8_t>& open,
                       const GraphParams& params);

}  // namespace map_processing
