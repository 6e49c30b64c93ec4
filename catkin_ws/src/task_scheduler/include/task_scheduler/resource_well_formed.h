#pragma once
/// Well-formedness at the level of resources (map_processing/well_formed.h for the lane graph): no endpoint's
/// resource lies on the way between two other endpoints, so that a vehicle waiting at an endpoint holds nothing
/// another needs to pass. It fails where an endpoint shares a cluster with a through node, even if the lanes
/// themselves are well-formed.
#include <string>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/resource_model.h"

namespace task_scheduler
{
struct ResourceWellFormedness
{
  bool well_formed = true;
  /// Endpoint nodes whose resource is on every way between two others (or shared with another), ascending.
  std::vector<map_processing::NodeId> offenders;
  std::string line;                  ///< "well_formed=yes" or "well_formed=no offenders=Dock-1,Loading-B"
  std::vector<std::string> details;  ///< a few pairs: "Dock-2 -> Truck-1 passes Dock-1"
};

/// The check on the resource graph: a vertex per resource, a move wherever consecutive stages of a route can be
/// (a node to an arc it may leave by and on to the other end, or across an endpoint's spur), each endpoint on
/// its node's resource.
ResourceWellFormedness wellFormed(const ResourceModel& model);

}  // namespace task_scheduler
