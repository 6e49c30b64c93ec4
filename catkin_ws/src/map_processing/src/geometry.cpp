#include "map_processing/geometry.h"

#include <algorithm>
#include <limits>

namespace map_processing
{
double polylineLength(const Polyline& line)
{
  double length = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
    length += distance(line[i - 1], line[i]);
  return length;
}

double distanceToSegment(Point2 p, Point2 a, Point2 b)
{
  const Point2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0)
    return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return distance(p, a + t * ab);
}

bool insidePolygon(Point2 p, const Polygon& polygon)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Point2 a = polygon[i];
    const Point2 b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

double distanceToPolygonBoundary(Point2 p, const Polygon& polygon)
{
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    best = std::min(best, distanceToSegment(p, polygon[j], polygon[i]));
  return best;
}

bool segmentsCross(Point2 a, Point2 b, Point2 c, Point2 d)
{
  const Point2 r = b - a, q = d - c;
  const double denominator = cross(r, q);
  if (std::fabs(denominator) < 1e-12)
    return false;
  const double t = cross(c - a, q) / denominator, u = cross(c - a, r) / denominator;
  return t > 1e-6 && t < 1.0 - 1e-6 && u > 1e-6 && u < 1.0 - 1e-6;
}

double distanceToPolyline(Point2 p, const Polyline& line)
{
  if (line.empty())
    return std::numeric_limits<double>::infinity();
  double best = distance(p, line.front());
  for (std::size_t k = 1; k < line.size(); ++k)
    best = std::min(best, distanceToSegment(p, line[k - 1], line[k]));
  return best;
}

}  // namespace map_processing
