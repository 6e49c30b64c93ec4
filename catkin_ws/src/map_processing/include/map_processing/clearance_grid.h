#pragma once
/// Rasterised free space of a floorplan with the exact Euclidean distance of every cell to
/// the nearest blocked cell: what lane generation and clearance checks run on, and what a
/// ROS node can publish as a nav_msgs/OccupancyGrid.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "map_processing/floorplan.h"
#include "map_processing/geometry.h"
#include "map_processing/graph_params.h"

namespace map_processing
{
/// Row-major grid of square cells: cell (i, j) is column i (x), row j (y), and covers
/// [origin.x + i * resolution, origin.x + (i + 1) * resolution) x the same in y, like
/// nav_msgs/OccupancyGrid. A cell is blocked when its centre lies outside every room or inside
/// an obstacle, or when an obstacle edge or wall line passes through it. The clearance of a cell
/// is the distance in metres from its centre to the nearest blocked cell centre (0 for blocked
/// cells), exact on the raster (Felzenszwalb-Huttenlocher distance transform).
///
/// Geometric accuracy: every point of a wall or obstacle lies in a blocked cell, so the true
/// distance to the geometry is at least clearance - resolution / sqrt(2).
class ClearanceGrid
{
public:
  /// An empty 0 x 0 grid.
  ClearanceGrid() = default;

  /// Rasterises a floorplan over its rooms' bounding box plus a blocked border of two cells. Any
  /// coordinates are safe: geometry beyond the grid is clipped, never indexed.
  /// @throws std::invalid_argument if the plan has no room, resolution is not positive, or the grid
  /// would have more than max_cells cells (the message names the floorplan).
  ClearanceGrid(const Floorplan& plan, double resolution, std::size_t max_cells = GraphParams().max_grid_cells);

  /// A grid from given blocked flags (row-major, width * height, non-zero = blocked).
  /// Cells outside the grid count as blocked, so clearances never exceed the distance to the border.
  /// @throws std::invalid_argument if the sizes disagree or resolution is not positive.
  ClearanceGrid(int width, int height, double resolution, Point2 origin, std::vector<std::uint8_t> blocked);

  /// Number of columns (x).
  int width() const { return width_; }
  /// Number of rows (y).
  int height() const { return height_; }
  /// Metres per cell.
  double resolution() const { return resolution_; }
  /// Map-frame position of the corner of cell (0, 0).
  Point2 origin() const { return origin_; }
  /// width() * height().
  std::size_t cells() const { return blocked_.size(); }

  /// Whether (i, j) is a cell of the grid.
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  /// Whether cell (i, j) is blocked; cells outside the grid are.
  bool blocked(int i, int j) const { return !contains(i, j) || blocked_[index(i, j)] != 0; }
  /// Clearance of cell (i, j) in metres; 0 outside the grid.
  double clearance(int i, int j) const { return contains(i, j) ? clearance_[index(i, j)] : 0.0; }

  /// Centre of cell (i, j).
  Point2 cellCenter(int i, int j) const;
  /// The cell containing p; false (and i, j untouched) if p is outside the grid.
  bool cellOf(Point2 p, int& i, int& j) const;

  /// Clearance at any point: bilinear interpolation between the four nearest cell centres
  /// (0 beyond the grid). Continuous, and changes by at most |dx| + |dy| between two points.
  double clearanceAt(Point2 p) const;

  /// Whether clearanceAt() is at least min_clearance at every point of segment [a, b].
  /// Samples every resolution / 4 and uses the slope bound of clearanceAt() between samples,
  /// so it is exact up to that bound: it may reject a segment whose clearance comes within about
  /// a tenth of a cell of min_clearance, it never accepts one that dips below.
  bool segmentClear(Point2 a, Point2 b, double min_clearance) const;

  /// Smallest clearanceAt() over samples every resolution / 4 of [a, b]; where (if given)
  /// receives the sample it was found at.
  double segmentMinClearance(Point2 a, Point2 b, Point2* where = nullptr) const;

  /// Cell values for nav_msgs/OccupancyGrid::data (same layout): 100 for blocked cells, 99 for
  /// free cells with clearance below min_clearance (the vehicle centre may not go there), else 0.
  std::vector<std::int8_t> occupancy(double min_clearance = 0.0) const;

  /// Blocked flags, row-major (index j * width + i).
  const std::vector<std::uint8_t>& blockedData() const { return blocked_; }
  /// Clearances in metres, row-major (index j * width + i).
  const std::vector<float>& clearanceData() const { return clearance_; }

private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width_ + i; }
  void rasterise(const Floorplan& plan);
  void computeClearance();

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  Point2 origin_;
  std::vector<std::uint8_t> blocked_;
  std::vector<float> clearance_;
};

}  // namespace map_processing
