#include "map_processing/graph_conversion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace map_processing
{
namespace
{
std::uint8_t toMessageKind(NodeKind kind)
{
  switch (kind)
  {
    case NodeKind::Loading:
      return warehouse_msgs::GraphNode::LOADING;
    case NodeKind::Unloading:
      return warehouse_msgs::GraphNode::UNLOADING;
    case NodeKind::Dock:
      return warehouse_msgs::GraphNode::DOCK;
    case NodeKind::Intersection:
      break;
  }
  return warehouse_msgs::GraphNode::INTERSECTION;
}

NodeKind fromMessageKind(std::uint8_t kind, std::uint32_t id)
{
  switch (kind)
  {
    case warehouse_msgs::GraphNode::INTERSECTION:
      return NodeKind::Intersection;
    case warehouse_msgs::GraphNode::LOADING:
      return NodeKind::Loading;
    case warehouse_msgs::GraphNode::UNLOADING:
      return NodeKind::Unloading;
    case warehouse_msgs::GraphNode::DOCK:
      return NodeKind::Dock;
  }
  throw std::invalid_argument("graph message: node " + std::to_string(id) + " has unknown kind " +
                              std::to_string(kind));
}

geometry_msgs::Point toPoint(Point2 p, double z = 0.0)
{
  geometry_msgs::Point point;
  point.x = p.x;
  point.y = p.y;
  point.z = z;
  return point;
}

}  // namespace

warehouse_msgs::WarehouseGraph toMessage(const LaneGraph& graph, const std::string& map_name)
{
  warehouse_msgs::WarehouseGraph message;
  message.header.frame_id = "map";
  message.map_name = map_name;
  message.vehicle_length = graph.footprint().vehicle_length;
  message.vehicle_width = graph.footprint().vehicle_width;
  message.load_length = graph.footprint().load_length;
  message.load_width = graph.footprint().load_width;
  message.vehicle_speed = graph.motion().speed;
  message.vehicle_yaw_rate = graph.motion().yaw_rate;
  message.vehicle_turn_threshold = graph.motion().turn_threshold;
  message.lift_up_s = graph.motion().lift_up_s;
  message.lift_down_s = graph.motion().lift_down_s;
  for (const LaneNode& node : graph.nodes())
  {
    warehouse_msgs::GraphNode out;
    out.id = node.id;
    out.x = node.position.x;
    out.y = node.position.y;
    out.kind = toMessageKind(node.kind);
    out.name = node.name;
    out.pallet_type = node.pallet_type;
    message.nodes.push_back(out);
  }
  for (const LaneArc& arc : graph.arcs())
  {
    warehouse_msgs::GraphArc out;
    out.id = arc.id;
    out.from = arc.from;
    out.to = arc.to;
    out.length = arc.length;
    out.capacity = arc.capacity;
    out.oneway = arc.oneway;
    for (const Point2& p : arc.points)
      out.points.push_back(toPoint(p));
    message.arcs.push_back(out);
  }
  return message;
}

LaneGraph fromMessage(const warehouse_msgs::WarehouseGraph& message)
{
  LaneGraph graph;
  const auto metres = [](const char* field, double value, bool zero_allowed)
  {
    if (!std::isfinite(value) || value < 0.0 || (!zero_allowed && value == 0.0))
      throw std::invalid_argument(std::string("graph message: ") + field + " is " + std::to_string(value) +
                                  (zero_allowed ? ", not a length >= 0 m" : ", not a length > 0 m") +
                                  " (the footprint the lanes were built for)");
    return value;
  };
  graph.setFootprint(
    {metres("vehicle_length", message.vehicle_length, false), metres("vehicle_width", message.vehicle_width, false),
     metres("load_length", message.load_length, true), metres("load_width", message.load_width, true)});
  const VehicleMotion motion{message.vehicle_speed, message.vehicle_yaw_rate, message.vehicle_turn_threshold,
                             message.lift_up_s, message.lift_down_s};
  const std::string motion_error = motion.validate();
  if (!motion_error.empty())
    throw std::invalid_argument("graph message: " + motion_error + " (how the vehicles move)");
  graph.setMotion(motion);
  for (std::size_t i = 0; i < message.nodes.size(); ++i)
  {
    const warehouse_msgs::GraphNode& node = message.nodes[i];
    if (node.id != i)
      throw std::invalid_argument("graph message: node at index " + std::to_string(i) + " has id " +
                                  std::to_string(node.id) + " (ids must be dense)");
    graph.addNode({node.x, node.y}, fromMessageKind(node.kind, node.id), node.name, node.pallet_type);
  }
  for (std::size_t j = 0; j < message.arcs.size(); ++j)
  {
    const warehouse_msgs::GraphArc& arc = message.arcs[j];
    if (arc.id != j)
      throw std::invalid_argument("graph message: arc at index " + std::to_string(j) + " has id " +
                                  std::to_string(arc.id) + " (ids must be dense)");
    Polyline points;
    for (const geometry_msgs::Point& p : arc.points)
      points.push_back({p.x, p.y});
    try
    {
      graph.addArc(arc.from, arc.to, points, arc.capacity, arc.oneway);
    }
    catch (const std::exception& e)
    {
      throw std::invalid_argument("graph message: arc " + std::to_string(arc.id) + ": " + e.what());
    }
  }
  return graph;
}

nav_msgs::OccupancyGrid toOccupancyGrid(const ClearanceGrid& grid, double min_clearance)
{
  nav_msgs::OccupancyGrid message;
  message.header.frame_id = "map";
  message.info.resolution = static_cast<float>(grid.resolution());
  message.info.width = static_cast<std::uint32_t>(grid.width());
  message.info.height = static_cast<std::uint32_t>(grid.height());
  message.info.origin.position = toPoint(grid.origin());
  message.info.origin.orientation.w = 1.0;
  message.data = grid.occupancy(min_clearance);
  return message;
}

visualization_msgs::MarkerArray toMarkers(const LaneGraph& graph)
{
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker base;
  base.header.frame_id = "map";
  base.pose.orientation.w = 1.0;
  base.action = visualization_msgs::Marker::ADD;

  int id = 0;
  for (const LaneArc& arc : graph.arcs())
  {
    visualization_msgs::Marker lane = base;
    lane.ns = "lanes";
    lane.id = id++;
    lane.type = visualization_msgs::Marker::LINE_STRIP;
    lane.scale.x = 0.05 + 0.03 * std::min(arc.capacity, 6u);
    lane.color.r = 0.95f;
    lane.color.g = arc.oneway ? 0.5f : 0.7f;
    lane.color.b = 0.1f;
    lane.color.a = 1.0f;
    for (const Point2& p : arc.points)
      lane.points.push_back(toPoint(p, 0.01));
    markers.markers.push_back(lane);
  }
  visualization_msgs::Marker nodes = base;
  nodes.ns = "nodes";
  nodes.id = 0;
  nodes.type = visualization_msgs::Marker::SPHERE_LIST;
  nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.25;
  nodes.color.r = nodes.color.g = nodes.color.b = 0.2f;
  nodes.color.a = 1.0f;
  for (const LaneNode& node : graph.nodes())
  {
    nodes.points.push_back(toPoint(node.position, 0.05));
    if (node.name.empty())
      continue;
    visualization_msgs::Marker label = base;
    label.ns = "labels";
    label.id = static_cast<int>(node.id);
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.pose.position = toPoint(node.position, 0.6);
    label.scale.z = 0.5;
    label.color.r = label.color.g = label.color.b = 0.1f;
    label.color.a = 1.0f;
    label.text = node.name;
    markers.markers.push_back(label);
  }
  markers.markers.push_back(nodes);
  return markers;
}

}  // namespace map_processing
