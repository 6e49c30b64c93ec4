#pragma once
/// The plane every package shares: a point (or vector) and a pose in metres and radians, their few
/// operations, and the angle wrap. Header-only and dependency-free, so that the on-vehicle controller, both
/// simulators and the map pipeline use one type for one concept (map_processing brings these names into its
/// namespace; nobody keeps a copy).
#include <cmath>

namespace warehouse_geometry
{
/// A point or vector in a frame, metres.
struct Point2
{
  double x = 0.0;
  double y = 0.0;
};

inline Point2 operator+(Point2 a, Point2 b)
{
  return {a.x + b.x, a.y + b.y};
}
inline Point2 operator-(Point2 a, Point2 b)
{
  return {a.x - b.x, a.y - b.y};
}
inline Point2 operator*(double s, Point2 a)
{
  return {s * a.x, s * a.y};
}
inline double dot(Point2 a, Point2 b)
{
  return a.x * b.x + a.y * b.y;
}
inline double cross(Point2 a, Point2 b)
{
  return a.x * b.y - a.y * b.x;
}
inline double norm(Point2 a)
{
  return std::hypot(a.x, a.y);
}
inline double distance(Point2 a, Point2 b)
{
  return norm(a - b);
}

/// The angle in (-pi, pi].
inline double wrapAngle(double a)
{
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

/// A planar pose: x, y in metres, yaw in radians counter-clockwise from the x axis (for a vehicle, the
/// heading of its length axis).
struct Pose2
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Point2 position() const { return {x, y}; }
};

/// The pose at a position with a heading.
inline Pose2 poseAt(Point2 position, double yaw)
{
  return {position.x, position.y, yaw};
}

/// a then b (b expressed in a's frame): the pose of b's frame in a's parent frame.
inline Pose2 compose(const Pose2& a, const Pose2& b)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

/// The inverse transform: compose(a, inverse(a)) is the identity.
inline Pose2 inverse(const Pose2& a)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrapAngle(-a.yaw)};
}

/// b seen from a: compose(a, between(a, b)) == b.
inline Pose2 between(const Pose2& a, const Pose2& b)
{
  return compose(inverse(a), b);
}

}  // namespace warehouse_geometry
