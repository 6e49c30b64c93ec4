#include "agv_controller/controller.h"

#include <stdexcept>

namespace agv_controller
{
namespace
{
ControllerParams checked(const ControllerParams& params)
{
  const std::string problem = params.validate();
  if (!problem.empty())
    throw std::invalid_argument("agv_controller: " + problem);
  return params;
}

EkfNoise noiseOf(const ControllerParams& p)
{
  EkfNoise noise;
  noise.trans_per_m = p.odom_trans_noise;
  noise.rot_per_rad = p.odom_rot_noise;
  noise.rot_per_m = p.odom_rot_per_m_noise;
  noise.min_fix_sigma_m = p.min_fix_sigma;
  noise.min_fix_sigma_rad = p.min_fix_sigma;
  noise.unknown_fix_sigma_m = p.unknown_fix_sigma;
  noise.unknown_fix_sigma_rad = p.unknown_fix_sigma;
  noise.fix_gate = p.fix_gate;
  noise.fix_gate_max_rejects = p.fix_gate_max_rejects;
  noise.fix_agree_count = p.fix_agree_count;
  return noise;
}

}  // namespace

Controller::Controller(const ControllerParams& params)
  : params_(checked(params)), ekf_(noiseOf(params_)), follower_(params_)
{
}

void Controller::odometry(double time, const Pose2& odom_pose, double stamp)
{
  ekf_.predictOdom(odom_pose);
  odom_history_.add(std::isnan(stamp) ? time : stamp, odom_pose);
  last_odom_time_ = time;
  last_odom_wall_ = wall_now_;
}

bool Controller::silent(double time, double since, double since_wall, double timeout) const
{
  if (!(time - since > timeout))
    return false;
  return std::isnan(wall_now_) || std::isnan(since_wall) || wall_now_ - since_wall > timeout;
}

Ekf::FixResult Controller::poseFix(double time, const Pose2& fix, const Eigen::Matrix3d& covariance, double stamp)
{
  Pose2 now = fix;
  if (const std::optional<Pose2> then = odom_history_.at(std::isnan(stamp) ? time : stamp))
    now = compose(fix, between(*then, ekf_.lastOdom()));
  else if (last_odom_time_ >= 0.0)
    return Ekf::FixResult::Stale;
  const Ekf::FixResult result = ekf_.updateFix(now, covariance);
  // Outliers count as fixes for the watchdog: the positioning system is alive, and a run of them
  // ends in a re-localisation.
  if (result != Ekf::FixResult::Unusable)
  {
    last_fix_time_ = time;
    last_fix_wall_ = wall_now_;
  }
  return result;
}

std::string Controller::followPath(double time, const std::vector<Point2>& points, double final_yaw, bool precise)
{
  if (!ekf_.initialised())
    return "lost: not localised (no pose fix yet)";
  if (last_odom_time_ < 0.0 || silent(time, last_odom_time_, last_odom_wall_, params_.odom_timeout_s))
    return "lost: no odometry";
  return follower_.setPath(points, final_yaw, precise, ekf_.pose());
}

void Controller::cancel()
{
  follower_.cancel();
}

bool Controller::stopped() const
{
  return follower_.lastCommand().v == 0.0 && follower_.lastCommand().w == 0.0;
}

VelocityCommand Controller::update(double time, double period)
{
  if (follower_.state() == FollowState::Following)
  {
    std::string lost;
    if (silent(time, last_odom_time_, last_odom_wall_, params_.odom_timeout_s))
      lost = "lost: no odometry for " + std::to_string(time - last_odom_time_) + " s";
    else if (silent(time, last_fix_time_, last_fix_wall_, params_.fix_timeout_s))
      lost = "lost: no pose fix for " + std::to_string(time - last_fix_time_) + " s";
    if (!lost.empty())
      follower_.abort(lost);
  }
  // A run of outliers: the estimate or the fixes are wrong, and driving on the estimate has put a vehicle
  // into a wall (it had slipped in a turn; ten refused fixes, 5 s, until it re-localised). Stand until
  // a fix is fused or the agreeing fixes re-localise (a vehicle standing still gives agreeing fixes).
  follower_.hold(params_.fix_doubt_hold > 0 && ekf_.rejects() >= params_.fix_doubt_hold);
  return follower_.update(ekf_.pose(), period);
}

}  // namespace agv_controller
