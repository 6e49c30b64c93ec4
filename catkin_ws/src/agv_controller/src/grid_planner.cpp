#include "agv_controller/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <queue>
#include <utility>

namespace agv_controller
{
namespace
{
struct Cell
{
  long i = 0;
  long j = 0;
};

std::string where(const Point2& p)
{
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

class Grid
{
public:
  explicit Grid(const OccupancyView& view) : view_(view) {}

  bool inside(const Cell& c) const
  {
    return c.i >= 0 && c.j >= 0 && static_cast<std::size_t>(c.i) < view_.width &&
           static_cast<std::size_t>(c.j) < view_.height;
  }
  std::size_t index(const Cell& c) const
  {
    return static_cast<std::size_t>(c.j) * view_.width + static_cast<std::size_t>(c.i);
  }
  Cell cell(std::size_t index) const
  {
    return {static_cast<long>(index % view_.width), static_cast<long>(index / view_.width)};
  }
  int value(const Cell& c) const { return view_.data[index(c)]; }
  bool free(const Cell& c) const { return inside(c) && value(c) == 0; }
  Cell cellOf(const Point2& p) const
  {
    return {static_cast<long>(std::floor((p.x - view_.origin.x) / view_.resolution)),
            static_cast<long>(std::floor((p.y - view_.origin.y) / view_.resolution))};
  }
  Point2 centre(const Cell& c) const
  {
    return {view_.origin.x + (static_cast<double>(c.i) + 0.5) * view_.resolution,
            view_.origin.y + (static_cast<double>(c.j) + 0.5) * view_.resolution};
  }
  /// Every cell the segment passes through is free: an exact traversal of the cells (Amanatides and Woo),
  /// where it passes a corner exactly both cells beside it count.
  bool clear(const Point2& a, const Point2& b) const
  {
    Cell c = cellOf(a);
    const Cell last = cellOf(b);
    if (!free(c))
      return false;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const long step_i = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const long step_j = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    const double inf = std::numeric_limits<double>::infinity();
    const double r = view_.resolution;
    // The segment's parameter t in [0, 1] at the next vertical and horizontal cell boundary, and per cell.
    const auto boundary = [&](double start, double origin, long index, long step, double delta)
    {
      if (step == 0)
        return inf;
      const double edge = origin + static_cast<double>(index + (step > 0 ? 1 : 0)) * r;
      return (edge - start) / delta;
    };
    double t_i = boundary(a.x, view_.origin.x, c.i, step_i, dx);
    double t_j = boundary(a.y, view_.origin.y, c.j, step_j, dy);
    const double dt_i = step_i == 0 ? inf : r / std::abs(dx);
    const double dt_j = step_j == 0 ? inf : r / std::abs(dy);
    for (std::size_t guard = 0; (c.i != last.i || c.j != last.j) && guard < view_.width + view_.height + 4; ++guard)
    {
      if (std::abs(t_i - t_j) < 1e-12)
      {
        // Through a corner: both cells beside it, then the diagonal one.
        if (!free({c.i + step_i, c.j}) || !free({c.i, c.j + step_j}))
          return false;
        c = {c.i + step_i, c.j + step_j};
        t_i += dt_i;
        t_j += dt_j;
      }
      else if (t_i < t_j)
      {
        c.i += step_i;
        t_i += dt_i;
      }
      else
      {
        c.j += step_j;
        t_j += dt_j;
      }
      if (!free(c))
        return false;
    }
    return c.i == last.i && c.j == last.j;
  }
  /// The free cell nearest to c within radius cells (breadth first), if any.
  bool nearestFree(const Cell& c, long radius, Cell& found) const
  {
    std::vector<char> seen(view_.width * view_.height, 0);
    std::deque<Cell> queue;
    if (inside(c))
    {
      queue.push_back(c);
      seen[index(c)] = 1;
    }
    while (!queue.empty())
    {
      const Cell at = queue.front();
      queue.pop_front();
      if (free(at))
      {
        found = at;
        return true;
      }
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      {
        const Cell next{at.i + di, at.j + dj};
        if (inside(next) && !seen[index(next)] && std::abs(next.i - c.i) <= radius && std::abs(next.j - c.j) <= radius)
        {
          seen[index(next)] = 1;
          queue.push_back(next);
        }
      }
    }
    return false;
  }

private:
  const OccupancyView& view_;
};

/// A* from one free cell to another; the cells in order, empty if the goal cannot be reached.
std::vector<Cell> search(const Grid& grid, std::size_t cells, const Cell& from, const Cell& to)
{
  constexpr double kDiagonal = 1.41421356237309505;
  const auto heuristic = [&](const Cell& c)
  {
    const double dx = std::abs(static_cast<double>(c.i - to.i)), dy = std::abs(static_cast<double>(c.j - to.j));
    return std::max(dx, dy) + (kDiagonal - 1.0) * std::min(dx, dy);
  };
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(cells, cells);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[grid.index(from)] = 0.0;
  open.push({heuristic(from), grid.index(from)});
  const std::size_t target = grid.index(to);
  while (!open.empty())
  {
    const auto [estimate, at] = open.top();
    open.pop();
    const Cell c = grid.cell(at);
    if (estimate > cost[at] + heuristic(c) + 1e-9)
      continue;  // a stale entry
    if (at == target)
      break;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
      {
        const Cell next{c.i + di, c.j + dj};
        if ((di == 0 && dj == 0) || !grid.free(next))
          continue;
        // Diagonally only between two free cells: the centre never cuts an obstacle's corner.
        if (di != 0 && dj != 0 && (!grid.free({c.i + di, c.j}) || !grid.free({c.i, c.j + dj})))
          continue;
        const double step = di != 0 && dj != 0 ? kDiagonal : 1.0;
        const std::size_t n = grid.index(next);
        if (cost[at] + step < cost[n])
        {
          cost[n] = cost[at] + step;
          parent[n] = at;
          open.push({cost[n] + heuristic(next), n});
        }
      }
  }
  std::vector<Cell> path;
  if (!std::isfinite(cost[target]))
    return path;
  for (std::size_t at = target; at != cells; at = parent[at])
    path.push_back(grid.cell(at));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::string OccupancyView::validate() const
{
  if (width == 0 || height == 0)
    return "the map is empty";
  if (data.size() != width * height)
    return "the map has " + std::to_string(data.size()) +
           " cells, not width x height = " + std::to_string(width * height);
  if (!(resolution > 0.0) || !std::isfinite(resolution) || !std::isfinite(origin.x) || !std::isfinite(origin.y))
    return "the map's resolution or origin is not a finite positive size";
  return "";
}

namespace
{
/// The grid with every free cell within cushion_m of a cell that is not free marked 99 too.
OccupancyView cushioned(const OccupancyView& view, double cushion_m)
{
  OccupancyView out = view;
  const auto r = static_cast<long>(std::ceil(cushion_m / view.resolution));
  const auto w = static_cast<long>(view.width), h = static_cast<long>(view.height);
  for (long j = 0; j < h; ++j)
    for (long i = 0; i < w; ++i)
    {
      if (view.data[static_cast<std::size_t>(j * w + i)] == 0)
        continue;
      for (long dj = -r; dj <= r; ++dj)
        for (long di = -r; di <= r; ++di)
        {
          const long x = i + di, y = j + dj;
          if (x >= 0 && y >= 0 && x < w && y < h && di * di + dj * dj <= r * r &&
              out.data[static_cast<std::size_t>(y * w + x)] == 0)
            out.data[static_cast<std::size_t>(y * w + x)] = 99;
        }
    }
  return out;
}

GridPlan planFree(const OccupancyView& view, const Point2& start, const Point2& goal, double max_start_offset_m)
{
  GridPlan plan;
  plan.error = view.validate();
  if (!plan.error.empty())
    return plan;
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(goal.x) || !std::isfinite(goal.y))
  {
    plan.error = "start or goal is not a finite position";
    return plan;
  }
  const Grid grid(view);
  const Cell goal_cell = grid.cellOf(goal);
  if (!grid.inside(goal_cell))
  {
    plan.error = "the goal " + where(goal) + " is outside the map";
    return plan;
  }
  if (!grid.free(goal_cell))
  {
    plan.error = "the goal " + where(goal) + " is in an obstacle or closer to one than the vehicle's clearance";
    return plan;
  }
  Cell start_cell = grid.cellOf(start);
  const long radius = static_cast<long>(std::ceil(max_start_offset_m / view.resolution));
  if (!grid.free(start_cell) && !grid.nearestFree(start_cell, radius, start_cell))
  {
    plan.error = "the vehicle at " + where(start) + " is not in free space (nor within " +
                 std::to_string(max_start_offset_m) + " m of it)";
    return plan;
  }
  const std::vector<Cell> cells = search(grid, view.width * view.height, start_cell, goal_cell);
  if (cells.empty())
  {
    plan.error = "no free path from " + where(start) + " to the goal " + where(goal);
    return plan;
  }
  // Few straight legs that stay free: from each point on along the cells while the next is still in sight.
  // The vehicle leaves a start outside free space straight for the first free cell.
  std::vector<Point2> waypoints;
  for (const Cell& c : cells)
    waypoints.push_back(grid.centre(c));
  waypoints.back() = goal;
  plan.points.push_back(start);
  std::size_t at = 0;
  if (!grid.free(grid.cellOf(start)))
    plan.points.push_back(waypoints[0]);
  Point2 from = plan.points.back();
  while (at + 1 < waypoints.size())
  {
    std::size_t next = at + 1;
    while (next + 1 < waypoints.size() && grid.clear(from, waypoints[next + 1]))
      ++next;
    from = waypoints[next];
    plan.points.push_back(from);
    at = next;
  }
  if (plan.points.size() == 1)  // start and goal in one cell
    plan.points.push_back(goal);
  return plan;
}

}  // namespace

GridPlan planOnGrid(const OccupancyView& view, const Point2& start, const Point2& goal, double max_start_offset_m,
                    double cushion_m)
{
  if (cushion_m > 0.0 && view.validate().empty())
  {
    GridPlan plan = planFree(cushioned(view, cushion_m), start, goal, max_start_offset_m + cushion_m);
    if (plan.error.empty())
      return plan;
  }
  return planFree(view, start, goal, max_start_offset_m);
}

}  // namespace agv_controller
