#pragma once
/// The vehicle's controller, ROS-free: localisation (Ekf) and path following (PathFollower) stepped by
/// update(time, period). The node feeds it odometry and pose fixes and sends what update() returns.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "agv_controller/controller_params.h"
#include "agv_controller/ekf.h"
#include "agv_controller/odom_history.h"
#include "agv_controller/path_follower.h"

namespace agv_controller
{
class Controller
{
public:
  /// @throws std::invalid_argument if params.validate() finds a problem
  explicit Controller(const ControllerParams& params);

  /// The wall clock now (s), where simulated time may run faster than it. The watchdogs (odometry, pose fix) then
  /// fire only when their timeout has run out in both: at 12x, a message held up for 43 ms of wall time in a
  /// loaded machine's transport is 0.52 s of simulated time, and two ODE vehicles were once retired for it
  /// ("lost: no odometry") while their odometry was on its way. A source that is dead stays silent in wall time
  /// too. Never set (or NaN): simulated time alone, as on a real vehicle, where the two are one.
  void setWallTime(double wall) { wall_now_ = wall; }

  /// Wheel odometry received at time (s): the pose in the odom frame, measured at stamp (NaN: at time).
  void odometry(double time, const Pose2& odom_pose, double stamp = std::nan(""));
  /// An absolute pose fix in the map frame with its (x, y, yaw) covariance (see Ekf::updateFix), received at time
  /// and taken at stamp (NaN: at time). It is fused as of stamp: moved on by the odometry since (OdomHistory).
  /// Stale if taken before the odometry kept.
  Ekf::FixResult poseFix(double time, const Pose2& fix, const Eigen::Matrix3d& covariance, double stamp = std::nan(""));

  /// Follows points (map frame), replacing any path (see PathFollower::setPath). "" if accepted, else
  /// the reason, starting with a fault code ("lost: ...", "path: ...").
  std::string followPath(double time, const std::vector<Point2>& points, double final_yaw, bool precise);
  /// Stops following; brakes to a stop.
  void cancel();

  /// One control step: the velocities to send. Checks the watchdogs (odometry, pose fix).
  VelocityCommand update(double time, double period);

  FollowState state() const { return follower_.state(); }
  /// Why the last path failed, "code: text" (codes as the GoTo FAULT's: lost, station, ...).
  const std::string& failure() const { return follower_.failure(); }
  double progress() const { return follower_.progress(); }
  double remaining() const { return follower_.remaining(); }
  double crossTrackRms() const { return follower_.crossTrackRms(); }
  /// Not moving (the last command is zero).
  bool stopped() const;

  bool localised() const { return ekf_.initialised(); }
  /// The estimate, map frame.
  Pose2 pose() const { return ekf_.pose(); }
  /// map -> odom for tf.
  Pose2 mapToOdom() const { return ekf_.mapToOdom(); }
  const Ekf& ekf() const { return ekf_; }
  const ControllerParams& params() const { return params_; }

private:
  ControllerParams params_;
  Ekf ekf_;
  PathFollower follower_;
  OdomHistory odom_history_;
  /// Whether a watchdog's timeout has run out since its last message at time since (and wall time since_wall).
  bool silent(double time, double since, double since_wall, double timeout) const;

  double last_odom_time_ = -1.0;
  double last_fix_time_ = -1.0;
  double wall_now_ = std::nan("");
  double last_odom_wall_ = std::nan("");
  double last_fix_wall_ = std::nan("");
};

}  // namespace agv_controller
