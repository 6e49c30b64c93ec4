#pragma once
/// A planar pose and the few operations on it the controller needs (map, odom and body frames).
#include <cmath>

namespace agv_controller
{
/// The angle in (-pi, pi].
inline double wrapAngle(double a)
{
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

/// A point in the map frame, metres.
struct Point2D
{
  double x = 0.0;
  double y = 0.0;
};

/// x, y in metres, yaw in radians counter-clockwise from the x axis.
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// a then b (b expressed in a's frame): the pose of b's frame in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

/// The inverse transform: compose(a, inverse(a)) is the identity.
inline Pose2D inverse(const Pose2D& a)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrapAngle(-a.yaw)};
}

/// b seen from a: compose(a, between(a, b)) == b.
inline Pose2D between(const Pose2D& a, const Pose2D& b)
{
  return compose(inverse(a), b);
}

}  // namespace agv_controller
