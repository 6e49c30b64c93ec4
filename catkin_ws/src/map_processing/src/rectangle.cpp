#include "map_processing/rectangle.h"

#include <algorithm>
#include <cmath>

namespace map_processing
{
namespace
{
Point2 across(Point2 axis)
{
  return {-axis.y, axis.x};
}

/// Distance from p to the rectangle, 0 inside.
double pointDistance(Point2 p, const Rectangle& r)
{
  const Point2 d = p - r.centre;
  const double u = std::max(0.0, std::fabs(dot(d, r.axis)) - r.half_length);
  const double v = std::max(0.0, std::fabs(dot(d, across(r.axis))) - r.half_width);
  return std::hypot(u, v);
}

/// The two corner sets' projections on an axis.
struct Spans
{
  double p_min = 1e300, p_max = -1e300, q_min = 1e300, q_max = -1e300;
};

Spans spansOn(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q, Point2 axis)
{
  Spans s;
  for (int k = 0; k < 4; ++k)
  {
    const double u = dot(p[k], axis), v = dot(q[k], axis);
    s.p_min = std::min(s.p_min, u);
    s.p_max = std::max(s.p_max, u);
    s.q_min = std::min(s.q_min, v);
    s.q_max = std::max(s.q_max, v);
  }
  return s;
}

/// Separating axis test on the four edge directions of two rectangles (p, q: their corners); apart(spans) says
/// whether spans separate.
template <typename Apart>
bool separated(const Rectangle& a, const Rectangle& b, const std::array<Point2, 4>& p, const std::array<Point2, 4>& q,
               Apart apart)
{
  for (const Point2 axis : {a.axis, across(a.axis), b.axis, across(b.axis)})
    if (apart(spansOn(p, q, axis)))
      return true;
  return false;
}

}  // namespace

Rectangle rectangleAt(Point2 centre, double heading, double length, double width)
{
  return {centre, {std::cos(heading), std::sin(heading)}, 0.5 * length, 0.5 * width};
}

std::array<Point2, 4> corners(const Rectangle& r)
{
  const Point2 a = r.half_length * r.axis, b = r.half_width * across(r.axis);
  return {r.centre + a + b, r.centre + a - b, r.centre - a - b, r.centre - a + b};
}

double rectangleGap(const Rectangle& a, const Rectangle& b)
{
  const std::array<Point2, 4> p = corners(a), q = corners(b);
  if (!separated(a, b, p, q, [](const Spans& s) { return s.p_max < s.q_min || s.q_max < s.p_min; }))
    return 0.0;
  // Disjoint convex rectangles: the nearest points include a corner of one of them.
  double gap = 1e300;
  for (const Point2& c : p)
    gap = std::min(gap, pointDistance(c, b));
  for (const Point2& c : q)
    gap = std::min(gap, pointDistance(c, a));
  return gap;
}

bool rectanglesOverlap(const Rectangle& a, const Rectangle& b)
{
  // Far apart (beyond the circumscribed circles): the common case, without the corners.
  const double reach = std::hypot(a.half_length, a.half_width) + std::hypot(b.half_length, b.half_width);
  const Point2 gap = a.centre - b.centre;
  if (dot(gap, gap) > reach * reach)
    return false;
  // Projections that only touch (within 1e-9 m) separate: touching edges do not overlap.
  return !separated(a, b, corners(a), corners(b),
                    [](const Spans& s) { return s.p_max <= s.q_min + 1e-9 || s.q_max <= s.p_min + 1e-9; });
}

}  // namespace map_processing
