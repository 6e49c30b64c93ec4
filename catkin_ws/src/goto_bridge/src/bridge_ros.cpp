#include "goto_bridge/bridge_ros.h"

#include <warehouse_params/ros_source.h>

#include <cmath>
#include <stdexcept>

#include <goto_protocol/auth.h>

namespace goto_bridge
{
namespace
{
using actionlib::SimpleClientGoalState;

/// A pose older than this is not reported.
constexpr double kPoseStaleS = 2.0;

void rosLog(int level, const std::string& text)
{
  if (level > 0)
    ROS_WARN_STREAM("goto_bridge: " << text);
  else
    ROS_INFO_STREAM("goto_bridge: " << text);
}

std::string lastName(const std::string& ns)
{
  const std::size_t slash = ns.find_last_of('/');
  return slash == std::string::npos ? ns : ns.substr(slash + 1);
}

}  // namespace

BridgeParams loadBridgeParams(const ros::NodeHandle& private_nh)
{
  BridgeParams p;
  warehouse_params::readStrictly(private_nh, p, {});
  if (p.link.vehicle_id.empty())
    p.link.vehicle_id = lastName(ros::this_node::getNamespace());
  const std::string problem = p.validate();
  if (!problem.empty())
    throw std::invalid_argument(private_nh.resolveName(problem.substr(0, problem.find(':'))) +
                                problem.substr(problem.find(':')));
  // Read now, so that a bad key file stops the node at once rather than once the scheduler is up.
  const std::string key_param = p.key_file.empty() ? "fleet_key_file" : "key_file";
  try
  {
    goto_protocol::loadVehicleKey(p.key_file, p.fleet_key_file, p.link.vehicle_id);
  }
  catch (const std::exception& e)
  {
    throw std::invalid_argument(private_nh.resolveName(key_param) + ": " + e.what());
  }
  return p;
}

ActionVehicle::ActionVehicle(ros::NodeHandle nh) : follow_(nh, "follow_path", false), lift_(nh, "lift", false)
{
  pose_sub_ = nh.subscribe("pose", 5, &ActionVehicle::onPose, this);
}

bool ActionVehicle::ready() const
{
  return follow_.isServerConnected() && lift_.isServerConnected() && have_pose_;
}

void ActionVehicle::followPath(const std::vector<goto_protocol::GotoPoint>& points, double final_yaw, bool precise)
{
  warehouse_msgs::FollowPathGoal goal;
  for (const goto_protocol::GotoPoint& p : points)
  {
    geometry_msgs::Point point;
    point.x = p.x;
    point.y = p.y;
    goal.points.push_back(point);
  }
  goal.final_yaw = final_yaw;
  goal.precise = precise;
  progress_ = 0.0;
  path_failure_.clear();
  path_stopped_ = false;
  path_sent_ = true;
  if (!follow_.isServerConnected())
  {
    path_failure_ = "internal: agv_controller's follow_path action server is not up";
    return;
  }
  follow_.sendGoal(goal, FollowClient::SimpleDoneCallback(), FollowClient::SimpleActiveCallback(),
                   [this](const warehouse_msgs::FollowPathFeedbackConstPtr& feedback)
                   { progress_ = feedback->progress_m; });
}

void ActionVehicle::stopPath()
{
  path_stopped_ = true;
  if (path_sent_ && path_failure_.empty())
    follow_.cancelGoal();
}

RequestState ActionVehicle::pathState() const
{
  if (!path_sent_ || path_stopped_)
    return RequestState::Idle;
  if (!path_failure_.empty())
    return RequestState::Failed;
  const SimpleClientGoalState state = follow_.getState();
  switch (state.state_)
  {
    case SimpleClientGoalState::PENDING:
    case SimpleClientGoalState::ACTIVE:
      return RequestState::Active;
    case SimpleClientGoalState::SUCCEEDED:
      return RequestState::Succeeded;
    default:
    {
      const auto result = follow_.getResult();
      path_failure_ =
        result && !result->reason.empty() ? result->reason : "internal: follow_path goal " + state.toString();
      return RequestState::Failed;
    }
  }
}

void ActionVehicle::lift(bool up)
{
  warehouse_msgs::LiftGoal goal;
  goal.up = up;
  lift_failure_.clear();
  lift_sent_ = true;
  if (!lift_.isServerConnected())
  {
    lift_failure_ = "agv_controller's lift action server is not up";
    return;
  }
  lift_.sendGoal(goal);
}

RequestState ActionVehicle::liftState() const
{
  if (!lift_sent_)
    return RequestState::Idle;
  if (!lift_failure_.empty())
    return RequestState::Failed;
  const SimpleClientGoalState state = lift_.getState();
  switch (state.state_)
  {
    case SimpleClientGoalState::PENDING:
    case SimpleClientGoalState::ACTIVE:
      return RequestState::Active;
    case SimpleClientGoalState::SUCCEEDED:
    {
      const auto result = lift_.getResult();
      if (result && !result->success)
      {
        lift_failure_ = result->reason;
        return RequestState::Failed;
      }
      return RequestState::Succeeded;
    }
    default:
    {
      const auto result = lift_.getResult();
      lift_failure_ = result && !result->reason.empty() ? result->reason : "lift goal " + state.toString();
      return RequestState::Failed;
    }
  }
}

void ActionVehicle::onPose(const geometry_msgs::PoseWithCovarianceStamped& msg)
{
  const auto& q = msg.pose.pose.orientation;
  pose_.x = msg.pose.pose.position.x;
  pose_.y = msg.pose.pose.position.y;
  pose_.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  pose_time_ = ros::WallTime::now();
  have_pose_ = std::isfinite(pose_.x) && std::isfinite(pose_.y) && std::isfinite(pose_.yaw);
}

bool ActionVehicle::pose(goto_protocol::PoseReport& pose) const
{
  if (!have_pose_ || (ros::WallTime::now() - pose_time_).toSec() > kPoseStaleS)
    return false;
  pose = pose_;
  return true;
}

BridgeRos::BridgeRos(ros::NodeHandle nh, const BridgeParams& params) : params_(params), vehicle_(nh)
{
  timer_ = nh.createSteadyTimer(ros::WallDuration(1.0 / params.poll_rate_hz), &BridgeRos::onTimer, this);
}

void BridgeRos::onTimer(const ros::SteadyTimerEvent&)
{
  if (!bridge_)
  {
    // Cached: asked of the master once, then updated by it, so polling it costs nothing.
    if (params_.link.port == 0 && (!ros::param::getCached(params_.port_param, params_.link.port) ||
                                   params_.link.port < 1 || params_.link.port > 65535))
    {
      params_.link.port = 0;
      ROS_INFO_STREAM_THROTTLE(10.0, "goto_bridge: waiting for the scheduler's port in " << params_.port_param);
      return;
    }
    ROS_INFO_STREAM("goto_bridge: vehicle " << params_.link.vehicle_id << ", scheduler at " << params_.link.host << ":"
                                            << params_.link.port);
    bridge_ = std::make_unique<Bridge>(params_, vehicle_, rosLog);
  }
  bridge_->poll(ros::SteadyTime::now().toSec());
}

}  // namespace goto_bridge
