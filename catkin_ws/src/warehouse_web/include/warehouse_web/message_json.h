#pragma once
/// The warehouse's messages as the page's JSON (the contract in README.md). No node handle needed: plain functions
/// of the messages, tested without a ROS master.
#include <nav_msgs/OccupancyGrid.h>
#include <warehouse_msgs/Mission.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>
#include <warehouse_msgs/WarehouseStatus.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace warehouse_web
{
/// idle, moving, waiting, lifting, fault, offline ("unknown" for a code no scheduler of ours sends).
std::string stateName(std::uint8_t state);

/// map_name, bounds (of the nodes and lane points, 1 m around), nodes, arcs and the vehicle's footprint.
nlohmann::json graphJson(const warehouse_msgs::WarehouseGraph& graph);
/// The grid's blocked cells (100: walls and obstacles, not the clearance around them) as runs per row.
nlohmann::json floorJson(const nav_msgs::OccupancyGrid& grid);
nlohmann::json vehiclesJson(const warehouse_msgs::VehicleStateArray& states);
/// stations, trucks (what they have loaded and, from missions, what they take next), missions and metrics.
/// missions: every mission known (warehouse_status/missions and the planner's pending ones), by id.
nlohmann::json statusJson(const warehouse_msgs::WarehouseStatus& status,
                          const std::map<std::uint32_t, warehouse_msgs::Mission>& missions);

}  // namespace warehouse_web
