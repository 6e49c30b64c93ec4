#include "map_processing/clearance_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace map_processing
{
namespace
{
/// Squared distance standing in for "no site": large, yet finite so that the parabola
/// intersections below stay finite numbers.
constexpr double kFar = 1e20;
/// Blocked border around the rooms' bounding box, in cells.
constexpr int kBorderCells = 2;
/// Float rounding of stored clearances, metres; segmentClear() asks for this much more.
constexpr double kSlack = 1e-6;

/// floor(value) as a cell index clamped to [lo, hi]: any double (1e300, NaN) gives a valid int,
/// where a plain cast would be undefined behaviour.
int clampedIndex(double value, int lo, int hi)
{
  if (!(value >= lo))
    return lo;
  if (value > hi)
    return hi;
  return static_cast<int>(value);
}

/// Clips segment [a, b] to the box [lo, hi] (Cohen-Sutherland); false if nothing of it is inside.
/// An end outside is moved onto the box edge it lies beyond, the edge's coordinate set exactly, so
/// that a segment from 1e300 to -1e300 keeps its place on the floor.
bool clipSegment(Point2& a, Point2& b, Point2 lo, Point2 hi)
{
  const auto outcode = [&](Point2 p)
  { return (p.x < lo.x ? 1 : 0) | (p.x > hi.x ? 2 : 0) | (p.y < lo.y ? 4 : 0) | (p.y > hi.y ? 8 : 0); };
  // Each pass moves one end onto one edge: at most four passes per end.
  for (int pass = 0; pass < 8; ++pass)
  {
    const int code_a = outcode(a);
    const int code_b = outcode(b);
    if ((code_a | code_b) == 0)
      return true;
    if ((code_a & code_b) != 0)
      return false;
    Point2& p = code_a != 0 ? a : b;
    const Point2 q = code_a != 0 ? b : a;
    const int code = code_a != 0 ? code_a : code_b;
    if (code & 1)
      p = {lo.x, p.y + (q.y - p.y) * ((lo.x - p.x) / (q.x - p.x))};
    else if (code & 2)
      p = {hi.x, p.y + (q.y - p.y) * ((hi.x - p.x) / (q.x - p.x))};
    else if (code & 4)
      p = {p.x + (q.x - p.x) * ((lo.y - p.y) / (q.y - p.y)), lo.y};
    else
      p = {p.x + (q.x - p.x) * ((hi.y - p.y) / (q.y - p.y)), hi.y};
  }
  return outcode(a) == 0 && outcode(b) == 0;
}

/// Felzenszwalb-Huttenlocher: d[q] = min_p (q - p)^2 + f[p], the lower envelope of parabolas
/// rooted at every p, in O(n). v and z are scratch of size n and n + 1.
void distanceTransform1d(const double* f, int n, double* d, int* v, double* z)
{
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q)
  {
    double s = 0.0;
    while (true)
    {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k])
        break;
      --k;  // z[0] is -infinity, so this stops at k == 0
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[k + 1] < q)
      ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

ClearanceGrid::ClearanceGrid(const Floorplan& plan, double resolution, std::size_t max_cells) : resolution_(resolution)
{
  if (!(resolution > 0.0))
    throw std::invalid_argument("ClearanceGrid: resolution must be positive");
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = min_x;
  double max_x = -min_x;
  double max_y = -min_x;
  for (const Polygon& room : plan.rooms)
    for (const Point2& p : room)
    {
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
  if (!(min_x <= max_x && min_y <= max_y) || !std::isfinite(max_x - min_x) || !std::isfinite(max_y - min_y))
    throw std::invalid_argument("ClearanceGrid: floorplan " + plan.source + " has no room with finite coordinates");

  const double cols = std::ceil((max_x - min_x) / resolution) + 2 * kBorderCells;
  const double rows = std::ceil((max_y - min_y) / resolution) + 2 * kBorderCells;
  if (!(cols * rows <= static_cast<double>(max_cells)))
  {
    char needs[96];
    std::snprintf(needs, sizeof needs, "%.6g cells at %.6g m", cols * rows, resolution);
    throw std::invalid_argument("ClearanceGrid: floorplan " + plan.source + " needs " + needs +
                                ", more than the limit of " + std::to_string(max_cells));
  }
  width_ = static_cast<int>(cols);
  height_ = static_cast<int>(rows);
  origin_ = {min_x - kBorderCells * resolution, min_y - kBorderCells * resolution};
  rasterise(plan);
  computeClearance();
}

ClearanceGrid::ClearanceGrid(int width, int height, double resolution, Point2 origin, std::vector<std::uint8_t> blocked)
  : width_(width), height_(height), resolution_(resolution), origin_(origin), blocked_(std::move(blocked))
{
  if (!(resolution > 0.0))
    throw std::invalid_argument("ClearanceGrid: resolution must be positive");
  if (width < 0 || height < 0 || blocked_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument("ClearanceGrid: blocked has " + std::to_string(blocked_.size()) + " cells, not " +
                                std::to_string(width) + " x " + std::to_string(height));
  computeClearance();
}

void ClearanceGrid::rasterise(const Floorplan& plan)
{
  blocked_.assign(static_cast<std::size_t>(width_) * height_, 1);

  // Even-odd scanline fill through cell centres, which matches insidePolygon() and costs
  // O(rows x edges) per polygon instead of a point-in-polygon test per cell.
  std::vector<double> crossings;
  auto fill = [&](const Polygon& polygon, std::uint8_t value)
  {
    if (polygon.size() < 3)
      return;
    double lo = polygon[0].y;
    double hi = lo;
    for (const Point2& p : polygon)
    {
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
    const int j0 = clampedIndex(std::floor((lo - origin_.y) / resolution_ - 0.5), 0, height_);
    const int j1 = clampedIndex(std::ceil((hi - origin_.y) / resolution_ - 0.5), -1, height_ - 1);
    for (int j = j0; j <= j1; ++j)
    {
      const double yc = origin_.y + (j + 0.5) * resolution_;
      crossings.clear();
      for (std::size_t e = 0, f = polygon.size() - 1; e < polygon.size(); f = e++)
      {
        const Point2 a = polygon[e];
        const Point2 b = polygon[f];
        if ((a.y > yc) != (b.y > yc))
          crossings.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t c = 0; c + 1 < crossings.size(); c += 2)
      {
        // cells whose centre x lies in [crossings[c], crossings[c + 1])
        const int i0 = clampedIndex(std::ceil((crossings[c] - origin_.x) / resolution_ - 0.5), 0, width_);
        const int i1 = clampedIndex(std::ceil((crossings[c + 1] - origin_.x) / resolution_ - 0.5) - 1, -1, width_ - 1);
        for (int i = i0; i <= i1; ++i)
          blocked_[index(i, j)] = value;
      }
    }
  };

  // Samples a quarter cell apart hit every cell the segment crosses except slivers of corners,
  // which keeps every point of the line within a few hundredths of a cell of a blocked cell.
  // Clipped to the grid first: a segment's samples are then bounded by the grid's size.
  const Point2 grid_lo = origin_;
  const Point2 grid_hi{origin_.x + width_ * resolution_, origin_.y + height_ * resolution_};
  auto markSegment = [&](Point2 a, Point2 b)
  {
    if (!clipSegment(a, b, grid_lo, grid_hi))
      return;
    const double length = distance(a, b);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_))));
    for (int s = 0; s <= steps; ++s)
    {
      int i = 0;
      int j = 0;
      if (cellOf(a + (static_cast<double>(s) / steps) * (b - a), i, j))
        blocked_[index(i, j)] = 1;
    }
  };

  for (const Polygon& room : plan.rooms)
    fill(room, 0);
  for (const Polygon& obstacle : plan.obstacles)
  {
    fill(obstacle, 1);
    // The fill only takes cells whose centre is inside; thin obstacles need their outline too.
    for (std::size_t e = 0, f = obstacle.size() - 1; e < obstacle.size(); f = e++)
      markSegment(obstacle[f], obstacle[e]);
  }
  for (const Polyline& wall : plan.wall_lines)
  {
    for (std::size_t e = 1; e < wall.size(); ++e)
      markSegment(wall[e - 1], wall[e]);
    if (wall.size() == 1)
      markSegment(wall[0], wall[0]);
  }
}

void ClearanceGrid::computeClearance()
{
  const std::size_t n = blocked_.size();
  clearance_.assign(n, 0.0f);
  if (n == 0)
    return;
  const int longest = std::max(width_, height_);
  std::vector<double> squared(n);
  for (std::size_t c = 0; c < n; ++c)
    squared[c] = blocked_[c] ? 0.0 : kFar;

  std::vector<double> f(longest);
  std::vector<double> d(longest);
  std::vector<int> v(longest);
  std::vector<double> z(longest + 1);
  // Columns, then rows: the 2-D squared distance is separable.
  for (int i = 0; i < width_; ++i)
  {
    for (int j = 0; j < height_; ++j)
      f[j] = squared[index(i, j)];
    distanceTransform1d(f.data(), height_, d.data(), v.data(), z.data());
    for (int j = 0; j < height_; ++j)
      squared[index(i, j)] = d[j];
  }
  for (int j = 0; j < height_; ++j)
  {
    double* row = &squared[index(0, j)];
    std::copy(row, row + width_, f.begin());
    distanceTransform1d(f.data(), width_, row, v.data(), z.data());
  }

  // Cells beyond the grid count as blocked; the nearest of them is straight across a side.
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i)
    {
      const std::size_t c = index(i, j);
      if (blocked_[c])
        continue;
      const int to_border = std::min(std::min(i + 1, width_ - i), std::min(j + 1, height_ - j));
      const double cells = std::min(std::sqrt(squared[c]), static_cast<double>(to_border));
      clearance_[c] = static_cast<float>(cells * resolution_);
    }
}

Point2 ClearanceGrid::cellCenter(int i, int j) const
{
  return {origin_.x + (i + 0.5) * resolution_, origin_.y + (j + 0.5) * resolution_};
}

bool ClearanceGrid::cellOf(Point2 p, int& i, int& j) const
{
  const double u = std::floor((p.x - origin_.x) / resolution_);
  const double v = std::floor((p.y - origin_.y) / resolution_);
  if (!(u >= 0.0 && v >= 0.0 && u < width_ && v < height_))
    return false;
  i = static_cast<int>(u);
  j = static_cast<int>(v);
  return true;
}

double ClearanceGrid::clearanceAt(Point2 p) const
{
  const double u = (p.x - origin_.x) / resolution_ - 0.5;
  const double v = (p.y - origin_.y) / resolution_ - 0.5;
  // Also rejects NaN; beyond the grid everything is blocked.
  if (!(u > -1.0 && v > -1.0 && u < width_ && v < height_))
    return 0.0;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int i = static_cast<int>(fu);
  const int j = static_cast<int>(fv);
  const double tx = u - fu;
  const double ty = v - fv;
  const double bottom = (1.0 - tx) * clearance(i, j) + tx * clearance(i + 1, j);
  const double top = (1.0 - tx) * clearance(i, j + 1) + tx * clearance(i + 1, j + 1);
  return (1.0 - ty) * bottom + ty * top;
}

bool ClearanceGrid::segmentClear(Point2 a, Point2 b, double min_clearance) const
{
  const double length = distance(a, b);
  const double need = min_clearance + kSlack;
  if (!(length > 0.0))
    return clearanceAt(a) >= need;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_))));
  const double step = length / steps;
  // clearanceAt() has slope at most |ux| + |uy| along unit direction u (each cell-to-cell
  // difference is at most one cell, the distance transform being 1-Lipschitz). Between samples
  // with values v0 and v1 a step apart it therefore stays above (v0 + v1 - slope * step) / 2.
  const double slope = (std::fabs(b.x - a.x) + std::fabs(b.y - a.y)) / length;
  double previous = clearanceAt(a);
  if (previous < need)
    return false;
  for (int s = 1; s <= steps; ++s)
  {
    const double value = clearanceAt(a + (static_cast<double>(s) / steps) * (b - a));
    if (value < need || value + previous - slope * step < 2.0 * need)
      return false;
    previous = value;
  }
  return true;
}

double ClearanceGrid::segmentMinClearance(Point2 a, Point2 b, Point2* where) const
{
  const double length = distance(a, b);
  const int steps = length > 0.0 ? std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_)))) : 0;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= steps; ++s)
  {
    const Point2 p = steps == 0 ? a : a + (static_cast<double>(s) / steps) * (b - a);
    const double value = clearanceAt(p);
    if (value < best)
    {
      best = value;
      if (where)
        *where = p;
    }
  }
  return best;
}

std::vector<std::int8_t> ClearanceGrid::occupancy(double min_clearance) const
{
  std::vector<std::int8_t> data(blocked_.size(), 0);
  for (std::size_t c = 0; c < data.size(); ++c)
    data[c] = blocked_[c] ? 100 : (clearance_[c] < min_clearance ? 99 : 0);
  return data;
}

}  // namespace map_processing
