#pragma once
/// rviz view of what the scheduler decided: each vehicle's route still ahead (thin) and the part of
/// it the supervisor has granted (thick), in the vehicle's colour, in the map frame.
#include <visualization_msgs/MarkerArray.h>
#include <warehouse_msgs/VehicleStateArray.h>

#include "map_processing/lane_graph.h"

namespace task_scheduler
{
/// Starts with a DELETEALL, so routes that ended do not linger.
visualization_msgs::MarkerArray routeMarkers(const map_processing::LaneGraph& graph,
                                             const warehouse_msgs::VehicleStateArray& states);

}  // namespace task_scheduler
