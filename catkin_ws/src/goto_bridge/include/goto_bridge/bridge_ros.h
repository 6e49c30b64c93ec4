#pragma once
/// The goto_bridge node: the Bridge over agv_controller's action servers (follow_path, lift) and its
/// pose estimate (topic pose), all relative to the vehicle's namespace.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/ros.h>
#include <warehouse_msgs/FollowPathAction.h>
#include <warehouse_msgs/LiftAction.h>

#include <memory>
#include <string>

#include "goto_bridge/bridge.h"

namespace goto_bridge
{
/// Reads ~parameters (names as BridgeParams' fields); vehicle_id defaults to the namespace's last name.
/// @throws std::invalid_argument naming the parameter if a value is invalid
BridgeParams loadBridgeParams(const ros::NodeHandle& private_nh);

/// VehicleInterface on actionlib clients of agv_controller.
class ActionVehicle : public VehicleInterface
{
public:
  explicit ActionVehicle(ros::NodeHandle nh);

  /// agv_controller's follow_path and lift servers are up and it has published a pose.
  bool ready() const override;
  void followPath(const std::vector<goto_protocol::GotoPoint>& points, double final_yaw, bool precise) override;
  void stopPath() override;
  RequestState pathState() const override;
  double pathProgress() const override { return progress_; }
  std::string pathFailure() const override { return path_failure_; }
  void lift(bool up) override;
  RequestState liftState() const override;
  std::string liftFailure() const override { return lift_failure_; }
  bool pose(goto_protocol::PoseReport& pose) const override;

private:
  using FollowClient = actionlib::SimpleActionClient<warehouse_msgs::FollowPathAction>;
  using LiftClient = actionlib::SimpleActionClient<warehouse_msgs::LiftAction>;

  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg);

  FollowClient follow_;
  LiftClient lift_;
  ros::Subscriber pose_sub_;
  bool path_sent_ = false;
  bool path_stopped_ = false;
  mutable std::string path_failure_;
  double progress_ = 0.0;
  bool lift_sent_ = false;
  mutable std::string lift_failure_;
  bool have_pose_ = false;
  goto_protocol::PoseReport pose_;
  ros::WallTime pose_time_;
};

class BridgeRos
{
public:
  BridgeRos(ros::NodeHandle nh, const BridgeParams& params);

private:
  void onTimer(const ros::SteadyTimerEvent& event);

  BridgeParams params_;
  ActionVehicle vehicle_;
  std::unique_ptr<Bridge> bridge_;  ///< once the scheduler's port is known
  ros::SteadyTimer timer_;
};

}  // namespace goto_bridge
