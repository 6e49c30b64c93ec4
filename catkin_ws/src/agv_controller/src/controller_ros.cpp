#include "agv_controller/controller_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <warehouse_msgs/LiftCommand.h>
#include <warehouse_params/ros_source.h>

#include <cmath>
#include <stdexcept>

namespace agv_controller
{
namespace
{
double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Pose2 poseOf(const geometry_msgs::Pose& pose)
{
  return {pose.position.x, pose.position.y, yawOf(pose.orientation)};
}

/// When a measurement was taken; an unset stamp: NaN, taken as received.
double stampOf(const std_msgs::Header& header)
{
  return header.stamp.isZero() ? std::nan("") : header.stamp.toSec();
}

}  // namespace

ControllerParams loadControllerParams(const ros::NodeHandle& private_nh)
{
  ControllerParams p;
  warehouse_params::readStrictly(private_nh, p, {});
  const std::string problem = p.validate();
  if (!problem.empty())
    throw std::invalid_argument(private_nh.resolveName(problem.substr(0, problem.find(':'))) +
                                problem.substr(problem.find(':')));
  return p;
}

ControllerRos::ControllerRos(ros::NodeHandle nh, const ControllerParams& params)
  : nh_(nh), controller_(params), lift_(params.lift_timeout_s)
{
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  lift_pub_ = nh_.advertise<warehouse_msgs::LiftCommand>("lift_cmd", 10);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
  odom_sub_ = nh_.subscribe("odom", 50, &ControllerRos::onOdom, this);
  fix_sub_ = nh_.subscribe("pose_fix", 10, &ControllerRos::onFix, this);
  lift_sub_ = nh_.subscribe("lift_state", 10, &ControllerRos::onLiftState, this);
  map_sub_ = nh_.subscribe(params.map_topic, 1, &ControllerRos::onMap, this);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("move_base/plan", 1, true);

  follow_server_ = std::make_unique<FollowServer>(nh_, "follow_path", false);
  follow_server_->registerGoalCallback([this] { onFollowGoal(); });
  follow_server_->registerPreemptCallback([this] { onPathPreempt(Source::FollowPath); });
  move_base_server_ = std::make_unique<MoveBaseServer>(nh_, "move_base", false);
  move_base_server_->registerGoalCallback([this] { onMoveBaseGoal(); });
  move_base_server_->registerPreemptCallback([this] { onPathPreempt(Source::MoveBase); });
  lift_server_ = std::make_unique<LiftServer>(nh_, "lift", false);
  lift_server_->registerGoalCallback([this] { onLiftGoal(); });
  lift_server_->registerPreemptCallback([this] { onLiftPreempt(); });
  follow_server_->start();
  move_base_server_->start();
  lift_server_->start();

  timer_ = nh_.createTimer(ros::Duration(1.0 / params.control_rate_hz), &ControllerRos::onTimer, this);
}

void ControllerRos::onOdom(const nav_msgs::Odometry& msg)
{
  odom_frame_ = msg.header.frame_id;
  // Reception time, not the stamp: the watchdogs ask whether messages still arrive, and a driver
  // that stamps badly must not look dead.
  controller_.setWallTime(ros::WallTime::now().toSec());
  controller_.odometry(ros::Time::now().toSec(), poseOf(msg.pose.pose), stampOf(msg.header));
}

void ControllerRos::onFix(const geometry_msgs::PoseWithCovarianceStamped& msg)
{
  if (!msg.header.frame_id.empty() && msg.header.frame_id != controller_.params().map_frame)
  {
    ROS_WARN_STREAM_THROTTLE(10.0, "pose_fix in frame '" << msg.header.frame_id << "', expected '"
                                                         << controller_.params().map_frame << "': ignored");
    return;
  }
  const auto& c = msg.pose.covariance;  // 6x6 row-major: x y z roll pitch yaw
  Eigen::Matrix3d cov;
  cov << c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35];
  controller_.setWallTime(ros::WallTime::now().toSec());
  switch (controller_.poseFix(ros::Time::now().toSec(), poseOf(msg.pose.pose), cov, stampOf(msg.header)))
  {
    case Ekf::FixResult::Unusable:
      ROS_WARN_THROTTLE(10.0, "pose_fix with an unusable covariance or pose: ignored");
      break;
    case Ekf::FixResult::Outlier:
      ROS_WARN_THROTTLE(10.0, "pose_fix far from the estimate: ignored as an outlier");
      break;
    case Ekf::FixResult::Relocalised:
      ROS_WARN("pose_fix: a run of outliers that agree with each other (or %d in a row): re-localised at the fix",
               controller_.params().fix_gate_max_rejects);
      break;
    case Ekf::FixResult::Stale:
      ROS_WARN_THROTTLE(10.0, "pose_fix stamped before the odometry kept (2 s): ignored as stale");
      break;
    case Ekf::FixResult::Fused:
      break;
  }
}

void ControllerRos::onLiftState(const warehouse_msgs::LiftState& msg)
{
  LiftStatus status;
  status.command_count = msg.command_count;
  status.up = msg.up;
  status.busy = msg.busy;
  status.loaded = msg.loaded;
  status.ok = msg.ok;
  status.reason = msg.reason;
  lift_.status(status);
}

void ControllerRos::releaseOther(Source taking)
{
  if (taking != Source::FollowPath && follow_server_->isActive())
  {
    warehouse_msgs::FollowPathResult result;
    result.success = false;
    result.reason = "replaced by a move_base goal";
    follow_server_->setAborted(result, result.reason);
  }
  if (taking != Source::MoveBase && move_base_server_->isActive())
    move_base_server_->setAborted(move_base_msgs::MoveBaseResult(), "replaced by a follow_path goal");
}

void ControllerRos::onFollowGoal()
{
  const auto goal = follow_server_->acceptNewGoal();
  releaseOther(Source::FollowPath);
  if (lift_.travelling(ros::Time::now().toSec()))
  {
    warehouse_msgs::FollowPathResult result;
    result.reason = "busy: the lift is moving";
    follow_server_->setAborted(result, result.reason);
    return;
  }
  std::vector<Point2> points;
  for (const auto& p : goal->points)
    points.push_back({p.x, p.y});
  controller_.setWallTime(ros::WallTime::now().toSec());
  const std::string refused = controller_.followPath(ros::Time::now().toSec(), points, goal->final_yaw, goal->precise);
  if (!refused.empty())
  {
    warehouse_msgs::FollowPathResult result;
    result.reason = refused;
    follow_server_->setAborted(result, refused);
    source_ = Source::None;
    return;
  }
  source_ = Source::FollowPath;
  publishing_ = true;
}

void ControllerRos::onMoveBaseGoal()
{
  const auto goal = move_base_server_->acceptNewGoal();
  releaseOther(Source::MoveBase);
  const std::string& frame = goal->target_pose.header.frame_id;
  std::string refused;
  if (!frame.empty() && frame != controller_.params().map_frame)
    refused =
      "move_base: goals in frame '" + frame + "' are not supported, only '" + controller_.params().map_frame + "'";
  else if (lift_.travelling(ros::Time::now().toSec()))
    refused = "busy: the lift is moving";
  else if (!map_)
    refused = "move_base: no map on " + controller_.params().map_topic + " yet (goals are planned on it)";
  else
  {
    // Through the free cells of the map from where the vehicle is, a precise stop with the goal's heading.
    const Pose2 target = poseOf(goal->target_pose.pose);
    const Pose2 here = controller_.pose();
    const GridPlan plan =
      planOnGrid(*map_, {here.x, here.y}, {target.x, target.y}, 0.5, controller_.params().move_base_cushion_m);
    controller_.setWallTime(ros::WallTime::now().toSec());
    refused = plan.error.empty() ? controller_.followPath(ros::Time::now().toSec(), plan.points, target.yaw, true)
                                 : "move_base: " + plan.error;
    if (refused.empty())
      publishPlan(plan.points);
  }
  if (!refused.empty())
  {
    move_base_server_->setAborted(move_base_msgs::MoveBaseResult(), refused);
    source_ = Source::None;
    return;
  }
  source_ = Source::MoveBase;
  publishing_ = true;
}

void ControllerRos::onMap(const nav_msgs::OccupancyGrid& msg)
{
  const auto& q = msg.info.origin.orientation;
  if ((!msg.header.frame_id.empty() && msg.header.frame_id != controller_.params().map_frame) ||
      std::abs(yawOf(q)) > 1e-6)
  {
    ROS_WARN_STREAM("map in frame '" << msg.header.frame_id << "' or rotated: ignored, move_base plans only on an "
                                     << "unrotated map in '" << controller_.params().map_frame << "'");
    return;
  }
  OccupancyView view;
  view.width = msg.info.width;
  view.height = msg.info.height;
  view.resolution = msg.info.resolution;
  view.origin = {msg.info.origin.position.x, msg.info.origin.position.y};
  view.data = msg.data;
  const std::string problem = view.validate();
  if (!problem.empty())
  {
    ROS_WARN_STREAM("map ignored: " << problem);
    return;
  }
  map_ = std::move(view);
}

void ControllerRos::publishPlan(const std::vector<Point2>& points)
{
  nav_msgs::Path path;
  path.header.stamp = ros::Time::now();
  path.header.frame_id = controller_.params().map_frame;
  for (const Point2& p : points)
  {
    geometry_msgs::PoseStamped pose;
    pose.header = path.header;
    pose.pose.position.x = p.x;
    pose.pose.position.y = p.y;
    pose.pose.orientation.w = 1.0;
    path.poses.push_back(pose);
  }
  plan_pub_.publish(path);
}

void ControllerRos::onPathPreempt(Source source)
{
  if (source_ == source)
  {
    controller_.cancel();
    source_ = Source::None;
  }
  if (source == Source::FollowPath && follow_server_->isActive())
  {
    warehouse_msgs::FollowPathResult result;
    result.reason = "preempted";
    result.cross_track_rms_m = controller_.crossTrackRms();
    follow_server_->setPreempted(result);
  }
  if (source == Source::MoveBase && move_base_server_->isActive())
    move_base_server_->setPreempted();
}

void ControllerRos::onLiftGoal()
{
  const auto goal = lift_server_->acceptNewGoal();
  if (controller_.state() == FollowState::Following || !controller_.stopped())
  {
    warehouse_msgs::LiftResult result;
    result.reason = "busy: the vehicle is moving";
    lift_server_->setAborted(result, result.reason);
    return;
  }
  warehouse_msgs::LiftResult result;
  switch (lift_.request(ros::Time::now().toSec(), goal->up))
  {
    case LiftTracker::Take::Send:
    {
      warehouse_msgs::LiftCommand cmd;
      cmd.up = goal->up;
      lift_pub_.publish(cmd);
      return;
    }
    case LiftTracker::Take::Adopted:
      return;  // the command under way answers this goal
    case LiftTracker::Take::Done:
      result.success = true;
      lift_server_->setSucceeded(result);
      return;
    case LiftTracker::Take::Busy:
      result.reason = "busy: the lift is travelling the other way";
      lift_server_->setAborted(result, result.reason);
      return;
  }
}

void ControllerRos::onLiftPreempt()
{
  lift_.cancel();
  if (lift_server_->isActive())
  {
    warehouse_msgs::LiftResult result;
    result.reason = "preempted (the lift may still move)";
    lift_server_->setPreempted(result);
  }
}

void ControllerRos::finishPath()
{
  const bool done = controller_.state() == FollowState::Done;
  if (source_ == Source::FollowPath && follow_server_->isActive())
  {
    warehouse_msgs::FollowPathResult result;
    result.success = done;
    result.reason = done ? "" : controller_.failure();
    result.cross_track_rms_m = controller_.crossTrackRms();
    if (done)
      follow_server_->setSucceeded(result);
    else
      follow_server_->setAborted(result, result.reason);
  }
  else if (source_ == Source::MoveBase && move_base_server_->isActive())
  {
    if (done)
      move_base_server_->setSucceeded();
    else
      move_base_server_->setAborted(move_base_msgs::MoveBaseResult(), controller_.failure());
  }
  if (!done)
    ROS_WARN_STREAM("path failed: " << controller_.failure());
  source_ = Source::None;
}

void ControllerRos::onTimer(const ros::TimerEvent&)
{
  const ros::Time now = ros::Time::now();
  if (last_update_.isZero() || now <= last_update_)
  {
    last_update_ = now;
    return;
  }
  const double period = std::min((now - last_update_).toSec(), 0.5);
  last_update_ = now;

  controller_.setWallTime(ros::WallTime::now().toSec());
  const VelocityCommand cmd = controller_.update(now.toSec(), period);
  if (publishing_)
  {
    geometry_msgs::Twist twist;
    twist.linear.x = cmd.v;
    twist.angular.z = cmd.w;
    cmd_pub_.publish(twist);
    publishing_ = controller_.state() == FollowState::Following || !controller_.stopped();
  }

  if (source_ != Source::None)
  {
    if (controller_.state() == FollowState::Following)
    {
      if (source_ == Source::FollowPath)
      {
        warehouse_msgs::FollowPathFeedback feedback;
        feedback.progress_m = controller_.progress();
        feedback.remaining_m = controller_.remaining();
        follow_server_->publishFeedback(feedback);
      }
      else
      {
        move_base_msgs::MoveBaseFeedback feedback;
        const Pose2 pose = controller_.pose();
        feedback.base_position.header.stamp = now;
        feedback.base_position.header.frame_id = controller_.params().map_frame;
        feedback.base_position.pose.position.x = pose.x;
        feedback.base_position.pose.position.y = pose.y;
        feedback.base_position.pose.orientation.z = std::sin(0.5 * pose.yaw);
        feedback.base_position.pose.orientation.w = std::cos(0.5 * pose.yaw);
        move_base_server_->publishFeedback(feedback);
      }
    }
    else
      finishPath();
  }

  const LiftTracker::Outcome lift = lift_.poll(now.toSec());
  if ((lift == LiftTracker::Outcome::Succeeded || lift == LiftTracker::Outcome::Failed) && lift_server_->isActive())
  {
    warehouse_msgs::LiftResult result;
    result.success = lift == LiftTracker::Outcome::Succeeded;
    result.reason = lift_.reason();
    if (result.success)
      lift_server_->setSucceeded(result);
    else
      lift_server_->setAborted(result, result.reason);
  }

  if (controller_.localised())
  {
    const Pose2 pose = controller_.pose();
    geometry_msgs::PoseWithCovarianceStamped msg;
    msg.header.stamp = now;
    msg.header.frame_id = controller_.params().map_frame;
    msg.pose.pose.position.x = pose.x;
    msg.pose.pose.position.y = pose.y;
    msg.pose.pose.orientation.z = std::sin(0.5 * pose.yaw);
    msg.pose.pose.orientation.w = std::cos(0.5 * pose.yaw);
    const Eigen::Matrix3d& p = controller_.ekf().covariance();
    const int index[3] = {0, 1, 5};  // x, y, yaw in the 6x6 covariance
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        msg.pose.covariance[index[r] * 6 + index[c]] = p(r, c);
    pose_pub_.publish(msg);
  }

  if (controller_.localised() && !odom_frame_.empty())
  {
    const Pose2 t = controller_.mapToOdom();
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = now;
    tf.header.frame_id = controller_.params().map_frame;
    tf.child_frame_id = odom_frame_;
    tf.transform.translation.x = t.x;
    tf.transform.translation.y = t.y;
    tf.transform.rotation.z = std::sin(0.5 * t.yaw);
    tf.transform.rotation.w = std::cos(0.5 * t.yaw);
    tf_.sendTransform(tf);
  }
}

}  // namespace agv_controller
