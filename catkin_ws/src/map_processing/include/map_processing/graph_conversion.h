#pragma once
/// Conversions between the core types and ROS messages (no master needed, so they test alone).
#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <string>

#include "map_processing/clearance_grid.h"
#include "map_processing/lane_graph.h"

namespace map_processing
{
/// The graph as a message (frame "map"); header.stamp is left for the caller.
warehouse_msgs::WarehouseGraph toMessage(const LaneGraph& graph, const std::string& map_name);

/// The graph of a message, as the other modules rebuild it.
/// @throws std::invalid_argument naming the node or arc if ids are not dense or an arc is invalid.
LaneGraph fromMessage(const warehouse_msgs::WarehouseGraph& message);

/// The clearance grid as an occupancy grid: 100 blocked, 99 too close for the vehicle centre, 0 free.
nav_msgs::OccupancyGrid toOccupancyGrid(const ClearanceGrid& grid, double min_clearance);

/// rviz markers: lanes (line strips, width by capacity), nodes and station labels.
visualization_msgs::MarkerArray toMarkers(const LaneGraph& graph);

}  // namespace map_processing
