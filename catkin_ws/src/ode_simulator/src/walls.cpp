// The floorplan's static geometry: rooms, obstacles and wall lines as thin boxes in one quadtree space.
#include <algorithm>
#include <cmath>

#include "world_impl.h"

namespace ode_simulator
{
namespace
{
using map_processing::Point2;

double polygonArea(const map_processing::Polygon& polygon)
{
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    area += map_processing::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * area;
}

}  // namespace

void World::Impl::createWallSpace(const map_processing::Floorplan& plan)
{
  // Static geometry: a quadtree over the floorplan's extent (collide2 of one geom with it only
  // visits the blocks it overlaps).
  double lo_x = 0.0, lo_y = 0.0, hi_x = 1.0, hi_y = 1.0;
  bool first = true;
  auto extend = [&](const std::vector<Point2>& points)
  {
    for (const Point2& p : points)
    {
      lo_x = first ? p.x : std::min(lo_x, p.x);
      lo_y = first ? p.y : std::min(lo_y, p.y);
      hi_x = first ? p.x : std::max(hi_x, p.x);
      hi_y = first ? p.y : std::max(hi_y, p.y);
      first = false;
    }
  };
  for (const auto& room : plan.rooms)
    extend(room);
  for (const auto& obstacle : plan.obstacles)
    extend(obstacle);
  for (const auto& line : plan.wall_lines)
    extend(line);
  const dVector3 centre = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.5 * params.wall_height_m, 0};
  const dVector3 extents = {hi_x - lo_x + 2.0, hi_y - lo_y + 2.0, params.wall_height_m + 1.0, 0};
  static_space = dQuadTreeSpaceCreate(nullptr, centre, extents, 6);
}

void World::Impl::addWalls(const map_processing::Floorplan& plan, std::vector<Box>& boxes)
{
  for (const auto& room : plan.rooms)
    addPolygon(room, false, boxes);
  for (const auto& obstacle : plan.obstacles)
    addPolygon(obstacle, true, boxes);
  for (const auto& line : plan.wall_lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      addWall(line[i], line[i + 1], 0.0, kWallThickness, boxes);
}

void World::Impl::addWall(Point2 a, Point2 b, double offset, double extra_length, std::vector<Box>& boxes)
{
  const Point2 d = b - a;
  const double length = map_processing::norm(d);
  if (length < 1e-6)
    return;
  const Point2 normal{-d.y / length, d.x / length};  // left of a -> b
  const Point2 centre = 0.5 * (a + b) + offset * normal;
  Box box{centre.x,
          centre.y,
          0.5 * params.wall_height_m,
          std::atan2(d.y, d.x),
          length + extra_length,
          kWallThickness,
          params.wall_height_m};
  dGeomID g = dCreateBox(static_space, box.length, box.width, box.height);
  dGeomSetPosition(g, box.x, box.y, box.z);
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, box.yaw);
  dGeomSetRotation(g, r);
  dGeomSetCategoryBits(g, kCatWall);
  dGeomSetCollideBits(g, 0);
  dGeomSetData(g, &wall_info);
  wall_geoms.push_back(g);
  boxes.push_back(box);
}

/// Area walls: each edge a thin box on the blocked side, so the free side's surface is the edge.
void World::Impl::addPolygon(const map_processing::Polygon& polygon, bool blocked_inside, std::vector<Box>& boxes)
{
  const bool ccw = polygonArea(polygon) > 0.0;  // interior on the left of each edge
  const double offset = 0.5 * kWallThickness * ((ccw == blocked_inside) ? 1.0 : -1.0);
  for (std::size_t i = 0; i < polygon.size(); ++i)
    addWall(polygon[i], polygon[(i + 1) % polygon.size()], offset, 0.0, boxes);
}

}  // namespace ode_simulator
