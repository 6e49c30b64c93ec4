#pragma once
/// The move_base planner: a path for the vehicle's centre through the free cells of an occupancy grid
/// (map_processing's `map`: 0 free, 99 closer to an obstacle than the vehicle's clearance, 100 an
/// obstacle, -1 unknown; only 0 is free, so a path that keeps to free cells touches no wall). A* over
/// 8-connected cells (no corner cutting), then shortened to the fewest straight legs that stay free.
/// ROS-free: the node hands it the grid.
#include <cstdint>
#include <string>
#include <vector>

#include "agv_controller/planar.h"

namespace agv_controller
{
/// An occupancy grid: cell (i, j) covers [origin + i * resolution, origin + (i + 1) * resolution) in x
/// (j in y); data is row-major from the origin (index j * width + i), as nav_msgs/OccupancyGrid.
struct OccupancyView
{
  std::size_t width = 0;
  std::size_t height = 0;
  double resolution = 0.0;  ///< m per cell
  Point2 origin;            ///< the lower left corner of cell (0, 0); the grid is not rotated
  std::vector<std::int8_t> data;

  /// "" if the fields fit together, else what is wrong.
  std::string validate() const;
};

struct GridPlan
{
  std::vector<Point2> points;  ///< from the start to the goal; empty if none
  std::string error;           ///< why there is none ("" if there is)
};

/// A free path from start to goal. The start may lie in a cell that is not free (the vehicle stands a
/// little inside the clearance margin): the path then leaves by the nearest free cell within
/// max_start_offset_m. The goal must be free. Errors say which point and why (outside the grid, in an
/// obstacle or too close to one, no free path). The path keeps cushion_m more than the margin where it
/// can (a path follower is a few cm off its path): it is planned first with the free cells that near
/// a cell not free taken as not free, and only if that finds none (a narrow passage, a goal or start
/// close to the margin) on the free cells themselves.
GridPlan planOnGrid(const OccupancyView& grid, const Point2& start, const Point2& goal, double max_start_offset_m = 0.5,
                    double cushion_m = 0.0);

}  // namespace agv_controller
