#include "map_processing/map_processing_ros.h"

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>
#include <warehouse_params/ros_source.h>

#include <stdexcept>

#include "map_processing/floorplan_reader.h"
#include "map_processing/graph_conversion.h"
#include "map_processing/graph_export.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
MapNodeParams loadMapNodeParams(const ros::NodeHandle& private_nh)
{
  MapNodeParams params;
  warehouse_params::readStrictly(private_nh, params, {});
  if (params.map_file.empty())
    throw std::invalid_argument(private_nh.resolveName("map_file") + ": required parameter missing");
  const FloorplanLimits& f = params.floorplan;
  const GraphParams& g = params.graph;
  std::string invalid = f.validate();
  if (invalid.empty())
    invalid = g.validate();
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

MapProcessingRos::MapProcessingRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
{
  const MapNodeParams params = loadMapNodeParams(private_nh);
  const Floorplan plan = readFloorplan(params.map_file, params.floorplan);
  const LaneBuildResult built = buildLaneGraphWithGrid(plan, params.graph);
  for (const std::string& warning : built.warnings)
    ROS_WARN_STREAM("map_processing: " << warning);
  ROS_INFO_STREAM("map_processing: " << params.map_file << ": " << summaryLine(built.graph));

  const ros::Time stamp = ros::Time::now();
  graph_msg_ = toMessage(built.graph, params.map_file);
  graph_msg_.header.stamp = stamp;
  nav_msgs::OccupancyGrid grid = toOccupancyGrid(built.grid, params.graph.clearance());
  grid.header.stamp = stamp;
  grid.info.map_load_time = stamp;

  graph_pub_ = nh.advertise<warehouse_msgs::WarehouseGraph>("warehouse_graph", 1, true);
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("lane_markers", 1, true);
  graph_srv_ = nh.advertiseService("get_graph", &MapProcessingRos::getGraph, this);
  graph_pub_.publish(graph_msg_);
  grid_pub_.publish(grid);
  marker_pub_.publish(toMarkers(built.graph));
}

bool MapProcessingRos::getGraph(warehouse_msgs::GetGraph::Request&, warehouse_msgs::GetGraph::Response& response)
{
  response.graph = graph_msg_;
  return true;
}

}  // namespace map_processing
