#pragma once
/// Which lane nodes and arcs must be one resource, and where vehicles stop on arcs, worked out from the floor the
/// vehicles' footprints cover (footprint_shapes.h) rather than from one distance whatever the headings.
///
/// What a vehicle covers, and what it holds meanwhile (two-phase moves: it turns and drives only once granted):
/// - standing at a node, heading along the arc it came by (or, at a dock, as it was put there): the node;
/// - turning in place at a node from the arc it came by to the one it leaves by, and driving along that arc until
///   it is clear of the node (the arc's hold there), or driving in from an arc's hold: the node and the arc;
/// - between an arc's holds: the arc;
/// - on an arc inside a cluster: the cluster; on an endpoint's spur that belongs to the endpoint: the endpoint and
///   the junction, since it is granted one before leaving the other.
/// Any two of these that different vehicles can be in at once (they hold no resource in common) must keep
/// ArcSpacing::clearance apart. Where two are closer, the cheapest of these makes them exclusive, in this order:
/// grow the hold of the arc concerned; forbid turning back at a through node (routes must not reverse there, see
/// ZoneLayout::turn_back); let an endpoint's spur belong to the endpoint; as a last resort merge the two resources.
/// Merging never stops at an endpoint for convenience: where the footprints leave no room, the endpoint shares a
/// resource with its neighbour and the layout says which, and how much room is missing.
///
/// One rule is taken from the supervisors rather than the floor: a leaf endpoint with its spur never holds two
/// vehicles (the second could only wait on the spur for the first, which could then never leave: a deadlock no
/// safety test grants). So what stands, turns or drives at a junction on the way out of such a branch, or on its
/// way in, is not checked against the branch itself.
#include <string>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/arc_spacing.h"
#include "task_scheduler/resource_model.h"

namespace task_scheduler
{
/// An endpoint that has to share its resource with a through node or another endpoint.
struct CrampedEndpoint
{
  map_processing::NodeId endpoint = map_processing::kNoNode;
  map_processing::NodeId with = map_processing::kNoNode;  ///< a node it shares the resource with
  /// How much farther from `with` it would have to be for its own resource (to 0.01 m; negative if unknown).
  double missing_m = -1.0;
  std::string text;  ///< "Dock-3 (node 5) shares a resource with node 11, a junction: 0.18 m short of room"
};

/// The outcome: resources, holds and turning rules.
struct ZoneLayout
{
  ResourcePartition partition;
  std::vector<double> hold_from, hold_to;  ///< per arc: its hold at arc.from and at arc.to
  /// Per node: whether a vehicle may turn back there (leave by the arc it came by). Not at through nodes where
  /// the turn would sweep another resource's footprint.
  std::vector<char> turn_back;
  std::vector<CrampedEndpoint> cramped;  ///< by endpoint node
};

/// Works the layout out for vehicles of this size on graph.
/// @param fixed if not null, the grouping to keep: only the holds are grown (and turning back stays allowed)
/// @throws std::invalid_argument if fixed does not fit the graph
ZoneLayout layoutZones(const map_processing::LaneGraph& graph, const ArcSpacing& spacing,
                       const ResourcePartition* fixed = nullptr);

}  // namespace task_scheduler
