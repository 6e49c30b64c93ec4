#pragma once
/// Plain 2-D geometry shared by the floorplan reader, the lane graph and its users.
#include <cmath>
#include <vector>

namespace map_processing
{
/// A point or vector in the map frame, metres.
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

/// Open chain of points.
using Polyline = std::vector<Point2>;
/// Simple polygon; the closing edge back to the first point is implied.
using Polygon = std::vector<Point2>;

/// Length of a polyline.
double polylineLength(const Polyline& line);
/// Shortest distance from p to segment [a, b].
double distanceToSegment(Point2 p, Point2 a, Point2 b);
/// Whether segments [a, b] and [c, d] cross at a point inside both (touching at an end does not count,
/// nor do parallel segments).
bool segmentsCross(Point2 a, Point2 b, Point2 c, Point2 d);
/// Shortest distance from p to a polyline (its first point if it has one only).
double distanceToPolyline(Point2 p, const Polyline& line);
/// Even-odd point-in-polygon test (points on the boundary may go either way).
bool insidePolygon(Point2 p, const Polygon& polygon);
/// Shortest distance from p to the boundary of a polygon.
double distanceToPolygonBoundary(Point2 p, const Polygon& polygon);

}  // namespace map_processing
