#pragma once
/// Wide aisles as two one-way lanes, one per direction (right-hand traffic), so that vehicles meet
/// side by side instead of head-on on one single-file lane.
#include "map_processing/clearance_grid.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// Replaces every through lane (both ends are junctions or stations with more than one lane) that
/// has room for it by two one-way lanes, offset to either side of the centre line, each keeping
/// params.clearance() everywhere: the aisles at least params.twoLaneMinWidth() wide (up to how well
/// the skeleton lane is centred). Each lane goes as far out as fits, up to half of
/// params.defaultLaneSeparation(), and at least half of params.laneSeparation(). Both lanes run a vehicle's length
/// along the centre line from each node (vehicles enter and leave junctions as on the single lane) and swerve out at
/// 30 degrees, so they meet at the junctions, which are the crossovers: every turn the single lane allowed stays
/// possible. One two-way lane stays where two would not do: dead ends (a vehicle turns back
/// at their end), lanes too short for the two transitions and two vehicles, lanes too narrow anywhere along them, and
/// lanes whose shifted ones would cross another lane or, off the centre line, come within a vehicle's clearance
/// whatever the headings plus half its length of a station they do not lead to (a dock in a row along the aisle).
/// @return the number of lanes split.
int splitTwoLaneAisles(LaneNetwork& net, const ClearanceGrid& grid, const GraphParams& params);

/// The polyline shifted sideways by `offset` metres (positive to the left of its direction), with
/// mitred corners. Where a segment is too short for the mitres at its ends (the inner side of a
/// rounded corner), the corner is cut: the result is a lane near the shifted line, for the caller's
/// clearance check to accept or not. Empty if a corner turns by more than 90 degrees.
Polyline offsetPolyline(const Polyline& line, double offset);

}  // namespace map_processing
