#pragma once
/// Path following for a differential-drive vehicle: pure pursuit on a polyline, a speed profile with
/// the acceleration limit that slows for curvature and comes to a stop at sharp corners and at the end,
/// turning in place where the heading error is large, then a station stop (corrections until within
/// the position tolerance) and the final heading.
#include <cstddef>
#include <string>
#include <vector>

#include "agv_controller/controller_params.h"
#include "agv_controller/planar.h"

namespace agv_controller
{
/// Velocities for the driver: linear.x (m/s) and angular.z (rad/s).
struct VelocityCommand
{
  double v = 0.0;
  double w = 0.0;
};

enum class FollowState
{
  Idle,       ///< no path
  Following,  ///< driving, turning or aligning
  Done,       ///< stopped at the end within the tolerances
  Failed      ///< stopped; see failure()
};

class PathFollower
{
public:
  /// params must be valid (ControllerParams::validate()).
  explicit PathFollower(const ControllerParams& params);

  /// Follows points (map frame) from pose; replaces any path, keeping the current speed so a path
  /// extended on the move is driven on without stopping. final_yaw NaN: any heading. precise: stop
  /// within position_tolerance (else coarse_position_tolerance). Returns "" or why the path is refused.
  std::string setPath(const std::vector<Point2>& points, double final_yaw, bool precise, const Pose2& pose);
  /// Drops the path and brakes to a stop.
  void cancel();
  /// Fails the path being followed (state Failed, failure()) and brakes to a stop.
  void abort(const std::string& failure);

  /// While held, a path being followed is kept but not driven: the vehicle brakes to a stop within the
  /// acceleration limits and stands, and drives on from there once released (the controller holds while its
  /// position is in doubt).
  void hold(bool held) { held_ = held; }
  bool held() const { return held_; }

  /// One control step at the estimated pose; dt: the step, s.
  VelocityCommand update(const Pose2& pose, double dt);

  FollowState state() const { return state_; }
  const std::string& failure() const { return failure_; }
  /// Along the path from its first point, m, in [0, length()].
  double progress() const;
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  double remaining() const { return length() - progress(); }
  /// RMS distance from the path while driving along it (not while turning in place or correcting), m.
  double crossTrackRms() const;
  /// The last command sent.
  const VelocityCommand& lastCommand() const { return last_; }

private:
  enum class Phase
  {
    Drive,       ///< along the current leg
    Reposition,  ///< correcting a missed station stop: face the point, drive straight to it
    Align        ///< turning to final_yaw
  };

  /// Projects pose on the current leg, moving the projection forward only.
  void project(const Point2& p);
  VelocityCommand drive(const Pose2& pose, double dt);
  VelocityCommand reposition(const Pose2& pose, double dt);
  VelocityCommand align(const Pose2& pose, double dt);
  /// Turns in place toward heading error err.
  VelocityCommand turn(double err, double dt) const;
  /// The speed allowed at s by the curvature and stop points ahead on the current leg.
  double profileSpeed(double s) const;
  /// At the last leg's end: check the position, then align or finish.
  void arrived(const Pose2& pose);
  /// last_ brought towards a stop by one step of the acceleration limits.
  VelocityCommand brake(double dt);
  VelocityCommand stopWith(FollowState state, const std::string& failure = "");

  ControllerParams params_;
  std::vector<Point2> points_;
  std::vector<double> s_;          ///< cumulative length at each point
  std::vector<double> v_limit_;    ///< speed limit at each point (curvature; 0 at leg ends)
  std::vector<std::size_t> legs_;  ///< the point index where each leg ends (sharp corners, the end)
  std::vector<double> bends_;      ///< arc lengths of the bends turned on bend_radius (within legs)
  double final_yaw_ = 0.0;
  bool precise_ = false;

  FollowState state_ = FollowState::Idle;
  Phase phase_ = Phase::Drive;
  std::string failure_;
  std::size_t leg_ = 0;
  std::size_t segment_ = 0;  ///< the segment [segment_, segment_ + 1] holding the projection
  double s_proj_ = 0.0;      ///< the projection's arc length (may exceed the leg end slightly)
  double lateral_ = 0.0;     ///< distance from the path at the projection
  bool turning_ = false;     ///< turning in place (hysteresis)
  int attempts_ = 0;
  VelocityCommand last_;
  bool held_ = false;
  double sq_sum_ = 0.0;
  std::size_t sq_count_ = 0;
};

}  // namespace agv_controller
