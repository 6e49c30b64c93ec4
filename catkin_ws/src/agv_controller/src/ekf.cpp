#include "agv_controller/ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>

namespace agv_controller
{
void Ekf::reset(const Pose2& pose, double sigma_xy, double sigma_yaw)
{
  x_ << pose.x, pose.y, wrapAngle(pose.yaw);
  p_ = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
  initialised_ = true;
}

void Ekf::predictOdom(const Pose2& odom_pose)
{
  if (!have_odom_)
  {
    last_odom_ = odom_pose;
    have_odom_ = true;
    return;
  }
  // The increment in the body frame at the previous reading: independent of odometry's drifted frame.
  const Pose2 d = between(last_odom_, odom_pose);
  last_odom_ = odom_pose;
  if (!initialised_)
    return;
  const double c = std::cos(x_(2)), s = std::sin(x_(2));
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * d.x - c * d.y;
  f(1, 2) = c * d.x - s * d.y;
  x_(0) += c * d.x - s * d.y;
  x_(1) += s * d.x + c * d.y;
  x_(2) = wrapAngle(x_(2) + d.yaw);
  const double dist = std::hypot(d.x, d.y);
  const double q_xy = noise_.trans_per_m * dist;
  const double q_yaw = noise_.rot_per_rad * std::abs(d.yaw) + noise_.rot_per_m * dist;
  p_ = f * p_ * f.transpose();
  p_ += Eigen::Vector3d(q_xy, q_xy, q_yaw).asDiagonal();
}

Ekf::FixResult Ekf::updateFix(const Pose2& fix, const Eigen::Matrix3d& cov)
{
  if (!cov.allFinite() || !std::isfinite(fix.x) || !std::isfinite(fix.y) || !std::isfinite(fix.yaw))
    return FixResult::Unusable;
  if (cov(0, 0) < 0.0 || cov(1, 1) < 0.0 || cov(2, 2) < 0.0)
    return FixResult::Unusable;
  Eigen::Matrix3d r = 0.5 * (cov + cov.transpose());
  const double min_xy = noise_.min_fix_sigma_m * noise_.min_fix_sigma_m;
  const double min_yaw = noise_.min_fix_sigma_rad * noise_.min_fix_sigma_rad;
  const double unknown_xy = noise_.unknown_fix_sigma_m * noise_.unknown_fix_sigma_m;
  const double unknown_yaw = noise_.unknown_fix_sigma_rad * noise_.unknown_fix_sigma_rad;
  for (int i = 0; i < 3; ++i)
  {
    if (r(i, i) == 0.0)
    {
      r.row(i).setZero();
      r.col(i).setZero();
      r(i, i) = i < 2 ? unknown_xy : unknown_yaw;
    }
    r(i, i) = std::max(r(i, i), i < 2 ? min_xy : min_yaw);
  }
  if (r.llt().info() != Eigen::Success)
    return FixResult::Unusable;
  if (!initialised_)
  {
    relocalise(fix, r);
    return FixResult::Fused;
  }
  Eigen::Vector3d innovation(fix.x - x_(0), fix.y - x_(1), wrapAngle(fix.yaw - x_(2)));
  const Eigen::Matrix3d s = p_ + r;
  const Eigen::Matrix3d s_inv = s.inverse();
  if (noise_.fix_gate > 0.0 && innovation.dot(s_inv * innovation) > noise_.fix_gate)
  {
    if (static_cast<int>(streak_.size()) >= noise_.fix_gate_max_rejects)
    {
      relocalise(fix, r);
      return FixResult::Relocalised;
    }
    streak_.push_back({fix, r, last_odom_});
    if (streakAgrees())
    {
      relocalise(fix, r);
      return FixResult::Relocalised;
    }
    return FixResult::Outlier;
  }
  streak_.clear();
  const Eigen::Matrix3d k = p_ * s_inv;
  x_ += k * innovation;
  x_(2) = wrapAngle(x_(2));
  // Joseph form: stays symmetric positive definite with small covariances.
  const Eigen::Matrix3d ik = Eigen::Matrix3d::Identity() - k;
  p_ = ik * p_ * ik.transpose() + k * r * k.transpose();
  return FixResult::Fused;
}

void Ekf::relocalise(const Pose2& fix, const Eigen::Matrix3d& cov)
{
  x_ << fix.x, fix.y, wrapAngle(fix.yaw);
  p_ = cov;
  initialised_ = true;
  streak_.clear();
}

bool Ekf::streakAgrees() const
{
  const int n = noise_.fix_agree_count;
  if (n <= 0 || static_cast<int>(streak_.size()) < n || noise_.fix_gate <= 0.0)
    return false;
  const Rejected& newest = streak_.back();
  for (std::size_t i = streak_.size() - n; i + 1 < streak_.size(); ++i)
  {
    const Rejected& older = streak_[i];
    // Moved on by the odometry since it came; the odometry's own uncertainty over that stretch is added.
    const Pose2 d = between(older.odom, newest.odom);
    const Pose2 moved = compose(older.fix, d);
    const double dist = std::hypot(d.x, d.y);
    const double q_xy = noise_.trans_per_m * dist;
    const double q_yaw = noise_.rot_per_rad * std::abs(d.yaw) + noise_.rot_per_m * dist;
    const Eigen::Matrix3d s = older.cov + newest.cov + Eigen::Vector3d(q_xy, q_xy, q_yaw).asDiagonal().toDenseMatrix();
    const Eigen::Vector3d diff(newest.fix.x - moved.x, newest.fix.y - moved.y, wrapAngle(newest.fix.yaw - moved.yaw));
    if (diff.dot(s.inverse() * diff) > noise_.fix_gate)
      return false;
  }
  return true;
}

Pose2 Ekf::mapToOdom() const
{
  return compose(pose(), inverse(last_odom_));
}

}  // namespace agv_controller
