#pragma once
/// Localisation: an extended Kalman filter on the map-frame pose (x, y, yaw). Wheel odometry enters as
/// the control input (its increments between two odometry readings, in the body frame), the absolute
/// pose fix as a measurement with its covariance. The map -> odom correction follows from the estimate
/// and the latest odometry pose (mapToOdom).
#include <Eigen/Core>
#include <vector>

#include "agv_controller/planar.h"

namespace agv_controller
{
/// How much the odometry is trusted.
struct EkfNoise
{
  double trans_per_m = 0.001;      ///< position sigma^2 (m^2) added per metre driven
  double rot_per_rad = 0.002;      ///< yaw sigma^2 (rad^2) added per radian turned
  double rot_per_m = 0.001;        ///< yaw sigma^2 (rad^2) added per metre driven
  double min_fix_sigma_m = 0.005;  ///< fixes claiming a smaller position sigma are taken as this
  double min_fix_sigma_rad = 0.005;
  /// Fixes whose covariance leaves a variance at 0 (unknown, as many drivers send) get this sigma.
  double unknown_fix_sigma_m = 0.05;
  double unknown_fix_sigma_rad = 0.05;
  /// Fixes farther than this (squared Mahalanobis distance, 3 dof; 16.27: p = 0.001) from the
  /// estimate are outliers and ignored; 0: no gate.
  double fix_gate = 16.27;
  /// This many outliers in a row: the estimate is what is wrong (the vehicle was moved, or started
  /// overconfident): re-localise at the next fix.
  int fix_gate_max_rejects = 10;
  /// This many outliers in a row that agree with each other (each moved on by the odometry since it came,
  /// within fix_gate of the newest) also say the estimate is wrong: re-localise at the newest at once. A
  /// glitch of the positioning system does not repeat itself; a vehicle pushed, or an odometry that slipped in
  /// a turn, gives fixes that agree. 0: only fix_gate_max_rejects.
  int fix_agree_count = 3;
};

class Ekf
{
public:
  explicit Ekf(const EkfNoise& noise = EkfNoise()) : noise_(noise) {}

  /// Starts from pose with covariance diag(sigma_xy^2, sigma_xy^2, sigma_yaw^2).
  void reset(const Pose2& pose, double sigma_xy, double sigma_yaw);
  /// Has been reset (or initialised by a fix).
  bool initialised() const { return initialised_; }

  /// An odometry reading (odom frame). The first one after construction only sets the reference.
  void predictOdom(const Pose2& odom_pose);
  /// What updateFix did with a fix.
  enum class FixResult
  {
    Fused,        ///< a measurement update (or the initialisation)
    Relocalised,  ///< after fix_agree_count agreeing or fix_gate_max_rejects outliers: restarts at this fix
    Outlier,      ///< outside the gate: ignored
    Unusable,     ///< NaN, or a covariance that is not one: ignored
    Stale         ///< (Controller::poseFix) taken before the odometry kept: ignored
  };
  /// An absolute pose fix; cov: row-major 3x3 of (x, y, yaw) as in PoseWithCovariance's x, y, yaw
  /// rows/columns. The first fix of an uninitialised filter initialises it.
  FixResult updateFix(const Pose2& fix, const Eigen::Matrix3d& cov);

  /// The estimate in the map frame.
  Pose2 pose() const { return {x_(0), x_(1), x_(2)}; }
  const Eigen::Matrix3d& covariance() const { return p_; }
  /// map -> odom: the transform that places the latest odometry pose at the estimate.
  Pose2 mapToOdom() const;
  /// The latest odometry pose given to predictOdom.
  const Pose2& lastOdom() const { return last_odom_; }
  /// Outliers in a row since the last fix fused (or re-localisation): how much the estimate is in doubt.
  int rejects() const { return static_cast<int>(streak_.size()); }

private:
  EkfNoise noise_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_ = Eigen::Matrix3d::Identity();
  Pose2 last_odom_;
  bool have_odom_ = false;
  bool initialised_ = false;
  /// The current run of outliers, each with its covariance and the odometry pose it came at.
  struct Rejected
  {
    Pose2 fix;
    Eigen::Matrix3d cov;
    Pose2 odom;
  };
  std::vector<Rejected> streak_;

  /// Whether the last fix_agree_count outliers, moved on to the latest odometry, agree with the newest.
  bool streakAgrees() const;
  void relocalise(const Pose2& fix, const Eigen::Matrix3d& cov);
};

}  // namespace agv_controller
