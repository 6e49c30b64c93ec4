#pragma once
/// The agv_controller node: translates the driver's topics (docs/vehicle_topics.md) and the action
/// goals into Controller calls, and runs the control loop on a ROS timer (ROS time: sim time works).
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <warehouse_msgs/FollowPathAction.h>
#include <warehouse_msgs/LiftAction.h>
#include <warehouse_msgs/LiftState.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agv_controller/controller.h"
#include "agv_controller/grid_planner.h"
#include "agv_controller/lift_tracker.h"

namespace agv_controller
{
/// Reads ~parameters (names as ControllerParams' fields, defaults from it).
/// @throws std::invalid_argument naming the parameter if a value is invalid
ControllerParams loadControllerParams(const ros::NodeHandle& private_nh);

class ControllerRos
{
public:
  /// nh: the vehicle's namespace (topics and actions are relative to it).
  ControllerRos(ros::NodeHandle nh, const ControllerParams& params);

private:
  using FollowServer = actionlib::SimpleActionServer<warehouse_msgs::FollowPathAction>;
  using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;
  using LiftServer = actionlib::SimpleActionServer<warehouse_msgs::LiftAction>;
  /// Which server's goal the controller is following.
  enum class Source
  {
    None,
    FollowPath,
    MoveBase
  };

  void onOdom(const nav_msgs::Odometry& msg);
  void onFix(const geometry_msgs::PoseWithCovarianceStamped& msg);
  void onLiftState(const warehouse_msgs::LiftState& msg);
  /// The map move_base plans on (latched: it comes once).
  void onMap(const nav_msgs::OccupancyGrid& msg);
  /// A move_base plan, as move_base publishes its own (rviz, tests).
  void publishPlan(const std::vector<Point2>& points);
  void onFollowGoal();
  void onMoveBaseGoal();
  void onLiftGoal();
  /// A preempt request: stop following (brake) and report preempted.
  void onPathPreempt(Source source);
  void onLiftPreempt();
  void onTimer(const ros::TimerEvent& event);
  /// Ends the goal of the other server (a new goal from one replaces the other's).
  void releaseOther(Source taking);
  void finishPath();

  ros::NodeHandle nh_;
  Controller controller_;
  LiftTracker lift_;
  ros::Publisher cmd_pub_, lift_pub_, pose_pub_;
  ros::Subscriber odom_sub_, fix_sub_, lift_sub_, map_sub_;
  ros::Publisher plan_pub_;
  std::optional<OccupancyView> map_;
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<FollowServer> follow_server_;
  std::unique_ptr<MoveBaseServer> move_base_server_;
  std::unique_ptr<LiftServer> lift_server_;
  ros::Timer timer_;
  Source source_ = Source::None;
  std::string odom_frame_;
  ros::Time last_update_;
  bool publishing_ = false;  ///< cmd_vel is sent while following and until the vehicle has stopped
};

}  // namespace agv_controller
