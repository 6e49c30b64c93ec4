#include "ode_simulator/ode_simulator_ros.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>
#include <warehouse_msgs/CollisionEvent.h>
#include <warehouse_msgs/LiftState.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <map_processing/graph_conversion.h>
#include <warehouse_params/ros_source.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ode_simulator
{
namespace
{
/// The lane graph the control side plans on, as map_processing publishes it (latched), waited for in wall time:
/// this node is the clock, so simulated time has not started and a ROS-time wait would never end.
/// @throws std::runtime_error when none comes within wait_s, std::invalid_argument for a malformed one
map_processing::LaneGraph waitForLanes(ros::NodeHandle& nh, double wait_s)
{
  warehouse_msgs::WarehouseGraph::ConstPtr graph;
  const ros::Subscriber sub = nh.subscribe<warehouse_msgs::WarehouseGraph>(
    "warehouse_graph", 1, [&graph](const warehouse_msgs::WarehouseGraph::ConstPtr& message) { graph = message; });
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait_s);
  while (!graph && ros::ok() && ros::WallTime::now() < until)
  {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  if (!graph)
    throw std::runtime_error("no lane graph on " + sub.getTopic() + " within graph_wait_s = " + std::to_string(wait_s) +
                             " s of wall time: the world takes its stations and start poses from map_processing's "
                             "graph; start map_processing (control.launch) first, or give it longer");
  ROS_INFO_STREAM("ode_simulator: the lane graph of " << graph->map_name << ", " << graph->nodes.size() << " nodes");
  return map_processing::fromMessage(*graph);
}

geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

visualization_msgs::Marker boxMarker(const std::string& ns, int id, const Box& box, float r, float g, float b)
{
  visualization_msgs::Marker m;
  m.header.frame_id = "map";
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::CUBE;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.position.x = box.x;
  m.pose.position.y = box.y;
  m.pose.position.z = box.z;
  m.pose.orientation = yawQuaternion(box.yaw);
  m.scale.x = box.length;
  m.scale.y = box.width;
  m.scale.z = box.height;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 0.9f;
  return m;
}

}  // namespace

NodeParams loadNodeParams(const ros::NodeHandle& private_nh)
{
  NodeParams p;
  if (private_nh.hasParam("pallet_size_m"))
    throw std::invalid_argument(
      private_nh.resolveName("pallet_size_m") +
      ": no longer read: pallets are pallet_length_m x pallet_width_m (1.2 x 0.8 by default)");
  warehouse_params::readStrictly(private_nh, p, {});
  const std::string invalid = p.validate();
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.resolveName(invalid.substr(0, invalid.find(':'))) +
                                invalid.substr(invalid.find(':')));
  return p;
}

OdeSimulatorRos::OdeSimulatorRos(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const NodeParams& params)
  : simulation_(params, waitForLanes(nh, params.graph_wait_s))
{
  const World& world = simulation_.world();
  clock_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  collisions_ = nh.advertise<warehouse_msgs::CollisionEvent>("/collisions", 100);
  pallet_events_ = nh.advertise<warehouse_msgs::PalletEvent>("/sim_pallet_events", 100);
  markers_ = private_nh.advertise<visualization_msgs::MarkerArray>("markers", 2);
  vehicles_.resize(world.vehicleCount());
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    Vehicle& vehicle = vehicles_[v];
    vehicle.name = World::vehicleName(v);
    ros::NodeHandle vnh(nh, vehicle.name);
    vehicle.odom = vnh.advertise<nav_msgs::Odometry>("odom", 10);
    vehicle.pose_fix = vnh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose_fix", 10);
    if (params.world.laser)
      vehicle.scan = vnh.advertise<sensor_msgs::LaserScan>("scan", 5);
    vehicle.ground_truth = vnh.advertise<nav_msgs::Odometry>("ground_truth", 10);
    vehicle.lift_state = vnh.advertise<warehouse_msgs::LiftState>("lift_state", 10, true);
    if (params.max_control_lag_s > 0.0 && !params.controller_heartbeat.empty())
      vehicle.heartbeat = vnh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        params.controller_heartbeat, 10,
        [this, v](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg)
        { simulation_.heartbeat(v, msg->header.stamp.toSec()); });
    vehicle.cmd_vel = vnh.subscribe<geometry_msgs::Twist>(
      "cmd_vel", 10, [this, v](const geometry_msgs::Twist::ConstPtr& msg) { onCmdVel(v, *msg); });
    vehicle.lift_cmd = vnh.subscribe<warehouse_msgs::LiftCommand>(
      "lift_cmd", 10, [this, v](const warehouse_msgs::LiftCommand::ConstPtr& msg) { onLiftCmd(v, *msg); });
    publishLiftState(simulation_.liftReport(v), world.time());
  }
  ROS_INFO_STREAM("ode_simulator: " << params.map << ", " << vehicles_.size() << " vehicles, " << world.walls().size()
                                    << " wall boxes, step " << params.world.step_s << " s, real_time_factor "
                                    << params.world.real_time_factor
                                    << (params.world.laser ? ", laser on" : ", laser off"));
}

OdeSimulatorRos::~OdeSimulatorRos() = default;

void OdeSimulatorRos::logClosestApproach()
{
  // At every delivery, so the last one is logged before the run's end takes the node down.
  const Approach& a = simulation_.world().closestApproach();
  if (!std::isfinite(a.gap))
    return;
  ROS_INFO("ode_simulator: closest approach %.3f m (%s - %s at (%.2f, %.2f), t = %.1f)", a.gap,
           World::vehicleName(a.vehicle).c_str(), World::vehicleName(a.other).c_str(), a.x, a.y, a.time);
}

void OdeSimulatorRos::onCmdVel(std::size_t v, const geometry_msgs::Twist& msg)
{
  if (!simulation_.command(v, {msg.linear.x, msg.angular.z}))
    ROS_WARN_STREAM_THROTTLE(5.0, vehicles_[v].name << "/cmd_vel: not finite, ignored");
}

void OdeSimulatorRos::onLiftCmd(std::size_t v, const warehouse_msgs::LiftCommand& msg)
{
  simulation_.lift(v, msg.up);
}

void OdeSimulatorRos::publishLiftState(const LiftReport& report, double time)
{
  const Vehicle& vehicle = vehicles_[report.vehicle];
  warehouse_msgs::LiftState msg;
  msg.header.stamp = ros::Time(time);
  msg.header.frame_id = vehicle.name + "/base_link";
  msg.command_count = report.command_count;
  msg.up = report.lift.up;
  msg.busy = report.lift.busy;
  msg.loaded = report.lift.loaded;
  msg.pallet_type = report.lift.pallet_type;
  msg.ok = report.lift.ok;
  msg.reason = report.lift.reason;
  vehicle.lift_state.publish(msg);
}

void OdeSimulatorRos::publish(const Outputs& out)
{
  for (const LiftReport& report : out.lift_reports)
    publishLiftState(report, out.time);
  for (const Collision& c : out.collisions)
  {
    warehouse_msgs::CollisionEvent msg;
    msg.header.stamp = ros::Time(c.time);
    msg.header.frame_id = "map";
    msg.a = World::vehicleName(c.vehicle);
    msg.b = c.wall ? "wall" : World::vehicleName(c.other);
    msg.position.x = c.x;
    msg.position.y = c.y;
    collisions_.publish(msg);
    ROS_WARN_STREAM("ode_simulator: collision " << msg.a << " - " << msg.b << " at (" << c.x << ", " << c.y
                                                << "), t = " << c.time);
  }
  for (const PalletEvent& e : out.pallet_events)
  {
    warehouse_msgs::PalletEvent msg;
    msg.header.stamp = ros::Time(e.time);
    msg.header.frame_id = "map";
    msg.kind = e.kind == PalletEvent::Kind::Produced ? warehouse_msgs::PalletEvent::PRODUCED
               : e.kind == PalletEvent::Kind::Picked ? warehouse_msgs::PalletEvent::PICKED
                                                     : warehouse_msgs::PalletEvent::DELIVERED;
    msg.pallet_id = static_cast<std::uint32_t>(e.pallet);
    msg.pallet_type = e.pallet_type;
    msg.station = e.station;
    msg.mission_id = -1;  // the simulator knows no missions
    if (e.kind != PalletEvent::Kind::Produced)
      msg.vehicle = World::vehicleName(e.vehicle);
    if (e.kind == PalletEvent::Kind::Delivered)
      msg.truck = e.station;
    pallet_events_.publish(msg);
    if (e.kind == PalletEvent::Kind::Delivered)
      logClosestApproach();
  }
  publishVehicles(out);
  if (out.clock)
  {
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(out.time);
    clock_.publish(clock);
  }
  if (out.markers && markers_.getNumSubscribers() > 0)
    publishMarkers();
}

void OdeSimulatorRos::publishVehicles(const Outputs& out)
{
  if (out.odometry.empty() && out.pose_fixes.empty() && !out.scans)
    return;
  const World& world = simulation_.world();
  const WorldParams& params = simulation_.params().world;
  const ros::Time stamp(out.time);
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    const Vehicle& vehicle = vehicles_[v];
    const std::string base = vehicle.name + "/base_link";
    if (!out.odometry.empty())
    {
      const Odometry& o = out.odometry[v];
      nav_msgs::Odometry msg;
      msg.header.stamp = stamp;
      msg.header.frame_id = vehicle.name + "/odom";
      msg.child_frame_id = base;
      msg.pose.pose.position.x = o.odom.x;
      msg.pose.pose.position.y = o.odom.y;
      msg.pose.pose.orientation = yawQuaternion(o.odom.yaw);
      msg.twist.twist.linear.x = o.odom_twist.linear;
      msg.twist.twist.angular.z = o.odom_twist.angular;
      for (int i : {0, 7, 35})  // x, y, yaw: grows with distance in truth; a nominal figure here
        msg.pose.covariance[i] = 0.01;
      for (int i : {14, 21, 28})
        msg.pose.covariance[i] = 1e6;  // z, roll, pitch: not estimated
      vehicle.odom.publish(msg);

      geometry_msgs::TransformStamped tf;
      tf.header = msg.header;
      tf.child_frame_id = base;
      tf.transform.translation.x = o.odom.x;
      tf.transform.translation.y = o.odom.y;
      tf.transform.rotation = msg.pose.pose.orientation;
      transforms.push_back(tf);

      nav_msgs::Odometry gt;
      gt.header.stamp = stamp;
      gt.header.frame_id = "map";
      gt.child_frame_id = base;
      gt.pose.pose.position.x = o.truth.x;
      gt.pose.pose.position.y = o.truth.y;
      gt.pose.pose.orientation = yawQuaternion(o.truth.yaw);
      gt.twist.twist.linear.x = o.true_twist.linear;
      gt.twist.twist.angular.z = o.true_twist.angular;
      vehicle.ground_truth.publish(gt);
    }
    if (!out.pose_fixes.empty())
    {
      const Pose2& fix = out.pose_fixes[v];
      geometry_msgs::PoseWithCovarianceStamped msg;
      msg.header.stamp = stamp;
      msg.header.frame_id = "map";
      msg.pose.pose.position.x = fix.x;
      msg.pose.pose.position.y = fix.y;
      msg.pose.pose.orientation = yawQuaternion(fix.yaw);
      const double sp = params.pose_fix_noise_m, sy = params.pose_fix_noise_rad;
      msg.pose.covariance[0] = msg.pose.covariance[7] = sp * sp;
      msg.pose.covariance[35] = sy * sy;
      msg.pose.covariance[14] = msg.pose.covariance[21] = msg.pose.covariance[28] = 1e6;
      vehicle.pose_fix.publish(msg);
    }
    if (out.scans && vehicle.scan.getNumSubscribers() > 0)
    {
      const Scan s = world.scan(v);
      sensor_msgs::LaserScan msg;
      msg.header.stamp = stamp;
      msg.header.frame_id = base;
      msg.angle_min = static_cast<float>(s.angle_min);
      msg.angle_increment = static_cast<float>(s.angle_increment);
      msg.angle_max = static_cast<float>(s.angle_min + s.angle_increment * (s.ranges.size() - 1));
      msg.scan_time = static_cast<float>(1.0 / params.laser_rate_hz);
      msg.range_min = 0.05f;
      msg.range_max = static_cast<float>(s.range_max);
      msg.ranges = s.ranges;
      vehicle.scan.publish(msg);
    }
  }
  if (!transforms.empty())
    tf_.sendTransform(transforms);  // one /tf message for the fleet
}

void OdeSimulatorRos::publishMarkers()
{
  const World& world = simulation_.world();
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = "map";
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);

  visualization_msgs::Marker walls;
  walls.header.frame_id = "map";
  walls.ns = "walls";
  walls.type = visualization_msgs::Marker::LINE_LIST;
  walls.action = visualization_msgs::Marker::ADD;
  walls.pose.orientation.w = 1.0;
  walls.scale.x = 0.1;
  walls.color.r = walls.color.g = walls.color.b = 0.4f;
  walls.color.a = 1.0f;
  for (const Box& box : world.walls())
  {
    const double c = std::cos(box.yaw) * 0.5 * box.length, s = std::sin(box.yaw) * 0.5 * box.length;
    geometry_msgs::Point a, b;
    a.x = box.x - c;
    a.y = box.y - s;
    b.x = box.x + c;
    b.y = box.y + s;
    a.z = b.z = 0.5;
    walls.points.push_back(a);
    walls.points.push_back(b);
  }
  array.markers.push_back(walls);

  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    const bool hit = world.inContact(v);
    array.markers.push_back(
      boxMarker("vehicles", static_cast<int>(v), world.chassis(v), hit ? 1.0f : 0.9f, hit ? 0.1f : 0.6f, 0.1f));
    visualization_msgs::Marker label = boxMarker("names", static_cast<int>(v), world.chassis(v), 1, 1, 1);
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.text = vehicles_[v].name;
    label.pose.position.z = 1.0;
    label.scale.x = label.scale.y = label.scale.z = 0.4;
    array.markers.push_back(label);
  }
  for (const PalletView& p : world.pallets())
    array.markers.push_back(boxMarker("pallets", p.pallet, p.box, 0.55f, 0.35f, 0.15f));
  const ros::Time stamp(world.time());
  for (auto& m : array.markers)
    m.header.stamp = stamp;
  markers_.publish(array);
}

void OdeSimulatorRos::run()
{
  publish(simulation_.start());  // time 0: clock, initial odometry, the first pallets
  if (simulation_.params().wait_for_controllers)
  {
    ROS_INFO("ode_simulator: time starts once every vehicle's controller listens");
    const auto ready = [this]
    {
      return std::all_of(vehicles_.begin(), vehicles_.end(),
                         [](const Vehicle& v) { return v.cmd_vel.getNumPublishers() > 0; });
    };
    while (ros::ok() && !ready())
    {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }
  const ros::WallTime start = ros::WallTime::now();
  const auto wall = [&start] { return (ros::WallTime::now() - start).toSec(); };
  while (ros::ok())
  {
    ros::spinOnce();
    const Simulation::Hold hold = simulation_.hold(wall());
    if (hold == Simulation::Hold::Wait)
    {
      ros::WallDuration(0.0002).sleep();
      continue;
    }
    if (hold == Simulation::Hold::Expired)
      ROS_WARN_THROTTLE(10.0, "ode_simulator: a controller has not answered for %.1f s of wall time; time goes on",
                        simulation_.params().control_wait_timeout_s);
    publish(simulation_.step());
    if (simulation_.finished())
      break;
    const double delay = simulation_.pacingDelay(wall());
    if (delay > 0.0)
      ros::WallDuration(delay).sleep();
  }
  const double seconds = wall();
  const World& world = simulation_.world();
  ROS_INFO_STREAM("ode_simulator: " << world.time() << " s simulated in " << seconds << " s wall ("
                                    << (seconds > 0.0 ? world.time() / seconds : 0.0) << "x real time), "
                                    << world.deliveries().size() << " pallets delivered");
}

}  // namespace ode_simulator
