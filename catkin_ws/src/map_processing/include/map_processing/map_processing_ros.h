#pragma once
/// The map_processing node: loads the floorplan named by ~map_file, builds the lane graph once
/// and publishes it (latched) with the occupancy grid and rviz markers.
#include <ros/ros.h>
#include <warehouse_msgs/GetGraph.h>
#include <warehouse_params/fields.h>

#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/graph_params.h"

namespace map_processing
{
/// Every parameter of the node, loaded in one place.
struct MapNodeParams
{
  std::string map_file;  ///< required: the .mif (its .mid beside it)
  FloorplanLimits floorplan;
  GraphParams graph;
};

/// Every parameter of the node once, by its name (config/default.yaml's): the map, the floorplan's limits and the
/// lane builder's parameters (not its derived ones, which have no parameter).
template <typename P, typename Visit, warehouse_params::IsParams<P, MapNodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("map_file", p.map_file);
  visit("max_room_size_m", p.floorplan.max_room_size_m);
  visit("max_coordinate_m", p.floorplan.max_coordinate_m);
  visit("vehicle_length", p.graph.vehicle_length);
  visit("vehicle_width", p.graph.vehicle_width);
  visit("load_length", p.graph.load_length);
  visit("load_width", p.graph.load_width);
  visit("vehicle_speed", p.graph.motion.speed);
  visit("vehicle_yaw_rate", p.graph.motion.yaw_rate);
  visit("vehicle_turn_threshold", p.graph.motion.turn_threshold);
  visit("lift_up_s", p.graph.motion.lift_up_s);
  visit("lift_down_s", p.graph.motion.lift_down_s);
  visit("safety_margin", p.graph.safety_margin);
  visit("resolution", p.graph.resolution);
  visit("vehicle_gap", p.graph.vehicle_gap);
  visit("min_spur_length", p.graph.min_spur_length);
  visit("simplify_tolerance", p.graph.simplify_tolerance);
  visit("two_lane_aisles", p.graph.two_lane_aisles);
  visit("two_lane_min_width", p.graph.two_lane_min_width);
  visit("open_area_roadmaps", p.graph.open_area_roadmaps);
  visit("open_area_clearance", p.graph.open_area_clearance);
  visit("roadmap_pitch", p.graph.roadmap_pitch);
}

/// Reads ~map_file, the FloorplanLimits and the GraphParams fields (same names) from the private
/// node handle, strictly (warehouse_params).
/// @throws std::invalid_argument naming the parameter that is missing or invalid.
MapNodeParams loadMapNodeParams(const ros::NodeHandle& private_nh);

class MapProcessingRos
{
public:
  /// Builds and publishes the graph. @throws on a bad parameter, map or graph (the message names it).
  MapProcessingRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

private:
  bool getGraph(warehouse_msgs::GetGraph::Request& request, warehouse_msgs::GetGraph::Response& response);

  ros::Publisher graph_pub_;
  ros::Publisher grid_pub_;
  ros::Publisher marker_pub_;
  ros::ServiceServer graph_srv_;
  warehouse_msgs::WarehouseGraph graph_msg_;
};

}  // namespace map_processing
