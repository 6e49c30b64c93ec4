#include "task_scheduler/footprint_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace task_scheduler
{
namespace
{
using map_processing::Point2;

constexpr double kTurnStep = 5.0 * M_PI / 180.0;  ///< footprints of a turn this far apart
/// Turns within this of half a turn may go either way.
constexpr double kHalfTurnSlack = 0.02;

}  // namespace

Bounds bounds(const Shape& s)
{
  const double ex = std::fabs(s.axis.x) * s.half_length + std::fabs(s.axis.y) * s.half_width + s.pad;
  const double ey = std::fabs(s.axis.y) * s.half_length + std::fabs(s.axis.x) * s.half_width + s.pad;
  return {s.centre.x - ex, s.centre.y - ey, s.centre.x + ex, s.centre.y + ey};
}

double shapeDistance(const Shape& a, const Shape& b)
{
  const double reach = std::hypot(a.half_length, a.half_width) + std::hypot(b.half_length, b.half_width);
  const double centres = map_processing::distance(a.centre, b.centre);
  if (centres > reach)
  {
    // Far apart: the exact distance matters only near the pads, and the circumscribed circles bound it.
    const double lower = centres - reach - a.pad - b.pad;
    if (lower > 1.0)
      return lower;
  }
  return std::max(0.0, map_processing::rectangleGap(a, b) - a.pad - b.pad);
}

double headingOf(Point2 d)
{
  return std::atan2(d.y, d.x);
}

Shape footprintAt(Point2 p, double heading, double length, double width)
{
  return {map_processing::rectangleAt(p, heading, length, width), 0.0};
}

Shape travelShape(Point2 a, Point2 b, double length, double width)
{
  const double d = map_processing::distance(a, b);
  const Point2 axis = d > 1e-12 ? (1.0 / d) * (b - a) : Point2{1.0, 0.0};
  return {{0.5 * (a + b), axis, 0.5 * (d + length), 0.5 * width}, 0.0};
}

std::vector<Shape> turnShapes(Point2 p, double from, double to, double length, double width)
{
  const double half_diagonal = 0.5 * std::hypot(length, width);
  const double turn = angleBetween(from, to);
  if (std::fabs(turn) > M_PI - kHalfTurnSlack)
    return {{{p, {1.0, 0.0}, 0.0, 0.0}, half_diagonal}};
  const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(turn) / kTurnStep)));
  // Between two footprints delta apart a point at radius r stays within 2 r sin(delta / 4) of one of them.
  const double pad = 2.0 * half_diagonal * std::sin(std::fabs(turn) / steps / 4.0);
  std::vector<Shape> out;
  for (int k = 0; k <= steps; ++k)
  {
    Shape s = footprintAt(p, from + turn * k / steps, length, width);
    s.pad = pad;
    out.push_back(s);
  }
  return out;
}

}  // namespace task_scheduler
