#include "warehousim/footprint.h"

#include <array>
#include <cmath>

namespace warehousim
{
namespace
{
using map_processing::Point2;

std::array<Point2, 4> corners(const Footprint& f)
{
  const Point2 along{std::cos(f.pose.yaw), std::sin(f.pose.yaw)};
  const Point2 across{-along.y, along.x};
  const Point2 a = (0.5 * f.length) * along, b = (0.5 * f.width) * across;
  const Point2 c = f.pose.position;
  return {c + a + b, c + a - b, c - a - b, c - a + b};
}

/// Whether the projections of both corner sets on axis are disjoint.
bool separated(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q, Point2 axis)
{
  double p_min = 1e300, p_max = -1e300, q_min = 1e300, q_max = -1e300;
  for (int k = 0; k < 4; ++k)
  {
    const double u = map_processing::dot(p[k], axis), v = map_processing::dot(q[k], axis);
    p_min = std::min(p_min, u);
    p_max = std::max(p_max, u);
    q_min = std::min(q_min, v);
    q_max = std::max(q_max, v);
  }
  return p_max <= q_min + 1e-9 || q_max <= p_min + 1e-9;
}

}  // namespace

bool overlap(const Footprint& a, const Footprint& b)
{
  // Far apart (beyond the circumscribed circles): the common case, without any trigonometry.
  const double reach = 0.5 * (std::hypot(a.length, a.width) + std::hypot(b.length, b.width));
  const Point2 gap = a.pose.position - b.pose.position;
  if (map_processing::dot(gap, gap) > reach * reach)
    return false;
  const std::array<Point2, 4> p = corners(a), q = corners(b);
  for (double yaw : {a.pose.yaw, b.pose.yaw})
  {
    const Point2 along{std::cos(yaw), std::sin(yaw)};
    if (separated(p, q, along) || separated(p, q, {-along.y, along.x}))
      return false;
  }
  return true;
}

}  // namespace warehousim
