#include "map_processing/open_area_roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace map_processing
{
std::vector<std::uint8_t> openAreaCells(const ClearanceGrid& grid, const GraphParams& params)
{
  const int w = grid.width(), h = grid.height();
  std::vector<std::uint8_t> open(grid.cells(), 0);
  if (w == 0 || h == 0)
    return open;
  // Distance of every cell to the nearest cell with the open clearance: the distance transform of a grid
  // whose "blocked" cells are those, padded so that its border (which counts as blocked) is farther away.
  // Cells within 1.5 times the open clearance of an open cell: the free discs, and the corners between them and
  // the walls (a room's corner cell is up to sqrt(2) times the clearance from the nearest open one). A corner left
  // out would be a scrap of free space of its own, whose skeleton a station could attach to.
  const double reach = 1.5 * params.open_area_clearance;
  const int pad = static_cast<int>(std::ceil(reach / grid.resolution())) + 2;
  const int pw = w + 2 * pad, ph = h + 2 * pad;
  std::vector<std::uint8_t> centres(static_cast<std::size_t>(pw) * ph, 0);
  bool any = false;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (grid.clearance(i, j) >= params.open_area_clearance)
      {
        centres[static_cast<std::size_t>(j + pad) * pw + (i + pad)] = 1;
        any = true;
      }
  if (!any)
    return open;
  const ClearanceGrid to_open(pw, ph, grid.resolution(), grid.origin(), std::move(centres));
  // The cells the skeleton works on (lane_extraction.cpp): clearance of at least the vehicle's plus a cell.
  const double inner = params.clearance() + grid.resolution();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      open[static_cast<std::size_t>(j) * w + i] =
        grid.clearance(i, j) >= inner && to_open.clearance(i + pad, j + pad) <= reach;
  return open;
}

namespace
{
bool isOpen(const ClearanceGrid& grid, const std::vector<std::uint8_t>& open, Point2 p)
{
  int i = 0, j = 0;
  return grid.cellOf(p, i, j) && open[static_cast<std::size_t>(j) * grid.width() + i] != 0;
}

/// Whether any cell within `reach` metres of p is open.
bool nearOpen(const ClearanceGrid& grid, const std::vector<std::uint8_t>& open, Point2 p, double reach)
{
  const int cells = static_cast<int>(std::ceil(reach / grid.resolution()));
  int ci = 0, cj = 0;
  if (!grid.cellOf(p, ci, cj))
    return false;
  for (int j = std::max(0, cj - cells); j <= std::min(grid.height() - 1, cj + cells); ++j)
    for (int i = std::max(0, ci - cells); i <= std::min(grid.width() - 1, ci + cells); ++i)
      if (open[static_cast<std::size_t>(j) * grid.width() + i] != 0)
        return true;
  return false;
}

}  // namespace

int addOpenAreaRoadmap(LaneNetwork& net, const ClearanceGrid& grid, const std::vector<std::uint8_t>& open,
                       const GraphParams& params)
{
  // The lattice, aligned on the open cells' bounding box so that it sits centred in it.
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i)
      if (open[static_cast<std::size_t>(j) * grid.width() + i])
      {
        const Point2 c = grid.cellCenter(i, j);
        min_x = std::min(min_x, c.x);
        max_x = std::max(max_x, c.x);
        min_y = std::min(min_y, c.y);
        max_y = std::max(max_y, c.y);
      }
  if (!(min_x <= max_x))
    return 0;
  const double pitch = params.roadmap_pitch;
  const int cols = static_cast<int>(std::floor((max_x - min_x) / pitch)) + 1;
  const int rows = static_cast<int>(std::floor((max_y - min_y) / pitch)) + 1;
  const Point2 first{min_x + 0.5 * (max_x - min_x - (cols - 1) * pitch),
                     min_y + 0.5 * (max_y - min_y - (rows - 1) * pitch)};
  // Lattice nodes keep room beside them for a vehicle parked at a station along the wall (one clear of another
  // whatever the headings), so that such a station gets a spur and a resource of its own.
  const double turn = params.clearance() + params.defaultLaneSeparation();
  const int skeleton_nodes = net.nodeCount();
  std::vector<int> node(static_cast<std::size_t>(cols) * rows, -1);
  std::vector<Point2> where(node.size());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      const Point2 p{first.x + c * pitch, first.y + r * pitch};
      where[static_cast<std::size_t>(r) * cols + c] = p;
      if (isOpen(grid, open, p) && grid.clearanceAt(p) >= turn)
        node[static_cast<std::size_t>(r) * cols + c] = net.addNode(p);
    }
  // Lanes between lattice neighbours that keep the clearance and cross no lane of the skeleton.
  std::vector<int> degree(node.size(), 0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (node[k] < 0)
        continue;
      for (const auto& [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}})
      {
        if (r + dr >= rows || c + dc >= cols)
          continue;
        const std::size_t n = static_cast<std::size_t>(r + dr) * cols + (c + dc);
        if (node[n] < 0 || !grid.segmentClear(where[k], where[n], params.clearance()) ||
            net.crosses({where[k], where[n]}))
          continue;
        net.addEdge(node[k], node[n], {where[k], where[n]});
        ++degree[k];
        ++degree[n];
      }
    }
  int added = 0;
  for (std::size_t k = 0; k < node.size(); ++k)
  {
    if (node[k] >= 0 && degree[k] == 0)
      net.removeNode(node[k]);
    else if (node[k] >= 0)
      ++added;
  }
  // Every dead end of the skeleton that stops at the open area (an aisle or a corridor opening into it): a
  // straight lane to the nearest lattice node it reaches with the clearance and without crossing a lane.
  // A corridor's skeleton ends about half its width short of where it opens into the area.
  const double reach = params.open_area_clearance;
  for (int n = 0; n < skeleton_nodes; ++n)
  {
    if (!net.node(n).alive || net.degree(n) != 1 || !nearOpen(grid, open, net.node(n).position, reach))
      continue;
    const Point2 p = net.node(n).position;
    std::vector<std::pair<double, int>> candidates;
    for (std::size_t k = 0; k < node.size(); ++k)
      if (node[k] >= 0 && net.node(node[k]).alive)
        candidates.emplace_back(distance(p, where[k]), node[k]);
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [d, lattice] : candidates)
    {
      if (d > 2.0 * pitch + params.open_area_clearance)
        break;
      const Polyline lane{p, net.node(lattice).position};
      if (d > 1e-6 && grid.segmentClear(lane.front(), lane.back(), params.clearance()) && !net.crosses(lane))
      {
        net.addEdge(n, lattice, lane);
        break;
      }
    }
  }
  return added;
}

}  // namespace map_processing
