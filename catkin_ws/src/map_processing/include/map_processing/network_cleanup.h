#pragma once
/// Clean-up passes over a LaneNetwork: what turns a raw skeleton into a graph a supervisor can
/// treat node by node and arc by arc as resources (no near-duplicate junctions, no tiny arcs,
/// no useless spurs).
#include "map_processing/clearance_grid.h"
#include "map_processing/lane_network.h"

namespace map_processing
{
/// Replaces every degree-2 intersection by one edge. Loops are made only if allow_loops.
/// @return nodes removed
int suppressDegreeTwoNodes(LaneNetwork& net, bool allow_loops);

/// Removes dead-end branches (edges to a degree-1 intersection) shorter than min_length where
/// they leave a junction, then joins the edges that become consecutive, until nothing changes.
/// A junction keeps its longest branch if all of them are short; isolated edges stay.
/// @return branches removed
int pruneShortSpurs(LaneNetwork& net, double min_length);

/// Merges intersections less than merge_distance apart whose straight connection keeps the
/// clearance, closest pair first, into one node on that connection (weighted by degree); edges
/// are extended to the merged node, loops shorter than min_loop_length dropped, and of parallel
/// edges that run within merge_distance of each other only the shorter kept.
/// @return merges done
int mergeCloseNodes(LaneNetwork& net, const ClearanceGrid& grid, double merge_distance, double clearance,
                    double min_loop_length);

/// Removes loops (edges from a node to itself) shorter than min_length.
/// @return loops removed
int dropShortLoops(LaneNetwork& net, double min_length);

/// simplifyPolyline() and then straightenEnds(end_radius) on every live edge.
void simplifyEdges(LaneNetwork& net, const ClearanceGrid& grid, double tolerance, double clearance, double end_radius);

/// Repeatedly removes intersections of degree 0 and 1 (dead ends leading to no station), but
/// never leaves a station without an edge.
/// @return nodes removed
int removeDeadEnds(LaneNetwork& net);

/// Splits every loop at half its length with a new intersection, since LaneGraph has no loops.
void splitLoops(LaneNetwork& net);

/// Removes the components that hold no station, if any component holds one.
/// @return nodes removed
int dropComponentsWithoutStations(LaneNetwork& net);

}  // namespace map_processing
