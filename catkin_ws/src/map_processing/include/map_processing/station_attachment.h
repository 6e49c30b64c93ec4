#pragma once
/// Connecting a floorplan's stations to a lane network.
#include "map_processing/clearance_grid.h"
#include "map_processing/floorplan.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// Adds every station of plan to net, in file order, with a straight approach edge to the nearest
/// point of the lane network (non-approach edges, or isolated nodes) that the station sees with
/// params.clearance() all the way. The approach ends at an intersection within
/// params.attachSnapDistance() of that point if it sees one, else at a new intersection splitting
/// the lane there. A station closer than params.station_on_lane_distance to a lane is put on the
/// lane itself (an intersection there becomes the station).
/// @throws GraphBuildError naming the station if its position lacks clearance, it coincides with
/// another station, its name is taken, or no clear approach exists.
void attachStations(LaneNetwork& net, const Floorplan& plan, const ClearanceGrid& grid, const GraphParams& params);

}  // namespace map_processing
