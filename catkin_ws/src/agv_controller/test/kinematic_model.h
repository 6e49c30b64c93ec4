#pragma once
/// A differential-drive vehicle for the tests: it executes velocity commands with noise, its wheel
/// odometry drifts (scale errors and noise), and an indoor positioning system gives noisy fixes.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "agv_controller/path_follower.h"
#include "agv_controller/planar.h"

namespace agv_controller
{
struct KinematicModel
{
  explicit KinematicModel(unsigned seed, const Pose2& start = Pose2()) : rng(seed), truth(start) {}

  std::mt19937 rng;
  Pose2 truth;                    ///< where the vehicle really is (map frame)
  Pose2 odom;                     ///< what its odometry says (odom frame, starts at 0)
  double velocity_noise = 0.03;   ///< relative sigma of the executed velocities
  double yaw_rate_noise = 0.01;   ///< rad/s sigma added to the executed yaw rate
  double odom_scale = 1.02;       ///< odometry overestimates distance by 2 %
  double odom_yaw_scale = 0.98;   ///< and underestimates turns by 2 %
  double odom_yaw_drift = 0.003;  ///< rad/s
  double fix_sigma = 0.02;        ///< m
  double fix_yaw_sigma = 0.02;    ///< rad

  /// Integrates one step of cmd over dt (exact arcs).
  void step(const VelocityCommand& cmd, double dt)
  {
    std::normal_distribution<double> unit(0.0, 1.0);
    const double v = cmd.v * (1.0 + velocity_noise * unit(rng));
    const double w = cmd.w * (1.0 + velocity_noise * unit(rng)) + yaw_rate_noise * unit(rng);
    truth = integrate(truth, v, w, dt);
    odom = integrate(odom, v * odom_scale, w * odom_yaw_scale + odom_yaw_drift, dt);
  }

  Pose2 fix()
  {
    std::normal_distribution<double> unit(0.0, 1.0);
    return {truth.x + fix_sigma * unit(rng), truth.y + fix_sigma * unit(rng),
            wrapAngle(truth.yaw + fix_yaw_sigma * unit(rng))};
  }

  Eigen::Matrix3d fixCovariance() const
  {
    return Eigen::Vector3d(fix_sigma * fix_sigma, fix_sigma * fix_sigma, fix_yaw_sigma * fix_yaw_sigma).asDiagonal();
  }

  static Pose2 integrate(const Pose2& p, double v, double w, double dt)
  {
    const double dyaw = w * dt;
    if (std::abs(dyaw) < 1e-9)
      return {p.x + v * dt * std::cos(p.yaw), p.y + v * dt * std::sin(p.yaw), p.yaw};
    const double r = v / w;
    return {p.x + r * (std::sin(p.yaw + dyaw) - std::sin(p.yaw)), p.y - r * (std::cos(p.yaw + dyaw) - std::cos(p.yaw)),
            wrapAngle(p.yaw + dyaw)};
  }
};

}  // namespace agv_controller
