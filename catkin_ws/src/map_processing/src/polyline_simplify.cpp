#include "map_processing/polyline_simplify.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace map_processing
{
Polyline simplifyPolyline(const Polyline& input, double tolerance, const ClearanceGrid& grid, double clearance)
{
  Polyline line;
  for (const Point2& p : input)
    if (line.empty() || distance(line.back(), p) > 1e-9)
      line.push_back(p);
  if (line.size() < 3)
  {
    if (line.size() == 1 && input.size() >= 2)
      line.push_back(input.back());  // a zero-length edge keeps both of its ends
    return line;
  }

  std::vector<char> keep(line.size(), 0);
  keep.front() = keep.back() = 1;
  // Explicit stack instead of recursion: skeleton chains have thousands of points.
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, line.size() - 1}};
  while (!stack.empty())
  {
    const auto [first, last] = stack.back();
    stack.pop_back();
    if (last <= first + 1)
      continue;
    std::size_t farthest = first + 1;
    double deviation = -1.0;
    for (std::size_t k = first + 1; k < last; ++k)
    {
      const double d = distanceToSegment(line[k], line[first], line[last]);
      if (d > deviation)
      {
        deviation = d;
        farthest = k;
      }
    }
    bool split = deviation > tolerance;
    if (!split && !grid.segmentClear(line[first], line[last], clearance))
    {
      split = true;
      // Straight but blocked (or within tolerance but cutting a corner): halve, which
      // bounds the work by O(n log n) even on collinear runs.
      if (deviation <= 1e-9)
        farthest = (first + last) / 2;
    }
    if (split)
    {
      keep[farthest] = 1;
      stack.push_back({first, farthest});
      stack.push_back({farthest, last});
    }
  }
  Polyline simplified;
  for (std::size_t k = 0; k < line.size(); ++k)
    if (keep[k])
      simplified.push_back(line[k]);
  return simplified;
}

Polyline straightenEnds(const Polyline& input, double radius, const ClearanceGrid& grid, double clearance)
{
  Polyline line = input;
  for (int pass = 0; pass < 2; ++pass)
  {
    // Skip as many vertices after line[0] as lie within radius, backing off until the
    // shortcut is clear; then the same from the other end.
    std::size_t beyond = 1;
    while (beyond + 1 < line.size() && distance(line[beyond], line[0]) <= radius)
      ++beyond;
    while (beyond > 1 && !grid.segmentClear(line[0], line[beyond], clearance))
      --beyond;
    line.erase(line.begin() + 1, line.begin() + beyond);
    std::reverse(line.begin(), line.end());
  }
  return line;
}

}  // namespace map_processing
