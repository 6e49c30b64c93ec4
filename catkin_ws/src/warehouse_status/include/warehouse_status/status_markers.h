#pragma once
/// rviz markers of the warehouse state: the lane graph with capacities, vehicles coloured by
/// state, each vehicle's route and granted arcs, pallets, station stock and truck loading progress.
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>

#include "warehouse_status/warehouse_state.h"

namespace warehouse_status
{
/// Colour of a vehicle state (r, g, b): idle grey, moving green, waiting orange, lifting blue,
/// fault red, offline black.
std::array<float, 3> modeColour(VehicleMode mode);

/// Every marker, frame "map"; ids are stable per namespace, so rviz updates them in place.
visualization_msgs::MarkerArray statusMarkers(const WarehouseState& state, const ros::Time& stamp);

}  // namespace warehouse_status
