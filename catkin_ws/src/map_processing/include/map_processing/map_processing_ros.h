#pragma once
/// The map_processing node: loads the floorplan named by ~map_file, builds the lane graph once
/// and publishes it (latched) with the occupancy grid and rviz markers.
#include <ros/ros.h>
#include <warehouse_msgs/GetGraph.h>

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

/// Reads ~map_file, the FloorplanLimits and the GraphParams fields (same names) from the private
/// node handle.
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
