#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agv_controller/grid_planner.h"

namespace agv_controller
{
namespace
{
/// A 10 x 6 m grid of 0.1 m cells from (0, 0), all free.
OccupancyView hall()
{
  OccupancyView grid;
  grid.width = 100;
  grid.height = 60;
  grid.resolution = 0.1;
  grid.data.assign(grid.width * grid.height, 0);
  return grid;
}

/// Marks the cells of [x0, x1) x [y0, y1) with value (100 an obstacle, 99 its margin).
void block(OccupancyView& grid, double x0, double y0, double x1, double y1, std::int8_t value = 100)
{
  for (std::size_t j = 0; j < grid.height; ++j)
    for (std::size_t i = 0; i < grid.width; ++i)
    {
      const double x = (static_cast<double>(i) + 0.5) * grid.resolution;
      const double y = (static_cast<double>(j) + 0.5) * grid.resolution;
      if (x >= x0 && x < x1 && y >= y0 && y < y1)
        grid.data[j * grid.width + i] = value;
    }
}

/// Every point of every leg, sampled finely, is on a free cell.
bool keepsToFreeCells(const OccupancyView& grid, const std::vector<Point2>& points, std::size_t from_leg = 0)
{
  for (std::size_t k = from_leg; k + 1 < points.size(); ++k)
    for (int s = 0; s <= 1000; ++s)
    {
      const double t = s / 1000.0;
      const double x = points[k].x + t * (points[k + 1].x - points[k].x);
      const double y = points[k].y + t * (points[k + 1].y - points[k].y);
      const auto i = static_cast<std::size_t>(std::floor(x / grid.resolution));
      const auto j = static_cast<std::size_t>(std::floor(y / grid.resolution));
      if (i >= grid.width || j >= grid.height || grid.data[j * grid.width + i] != 0)
        return false;
    }
  return true;
}

TEST(GridPlannerTest, AnOpenHallIsOneStraightLeg)
{
  const GridPlan plan = planOnGrid(hall(), {1.0, 1.0}, {8.0, 4.5});
  ASSERT_EQ(plan.error, "");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.points.back().x, 8.0);
  EXPECT_DOUBLE_EQ(plan.points.back().y, 4.5);
}

TEST(GridPlannerTest, AGoalBehindARackGoesRoundItWithoutTouchingIt)
{
  // The finding: move_base drove a straight line, into the rack between the vehicle and its goal.
  OccupancyView grid = hall();
  block(grid, 4.0, 0.0, 5.0, 4.5);       // a rack from the wall, a gap above it
  block(grid, 3.8, 0.0, 5.2, 4.7, 99);   // its clearance margin
  block(grid, 4.0, 0.0, 5.0, 4.5, 100);  // the rack itself again on top
  const GridPlan plan = planOnGrid(grid, {2.0, 1.0}, {7.0, 1.0});
  ASSERT_EQ(plan.error, "");
  EXPECT_GE(plan.points.size(), 3u);
  EXPECT_TRUE(keepsToFreeCells(grid, plan.points));
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < plan.points.size(); ++k)
    length += std::hypot(plan.points[k + 1].x - plan.points[k].x, plan.points[k + 1].y - plan.points[k].y);
  EXPECT_LT(length, 1.15 * (2 * std::hypot(2.0, 3.8) + 1.4)) << "round the rack's end, not a detour";
}

TEST(GridPlannerTest, GoalsInObstaclesOrTheirMarginAreRefusedWithTheReason)
{
  OccupancyView grid = hall();
  block(grid, 4.0, 0.0, 5.0, 6.0);
  block(grid, 6.0, 0.0, 6.2, 6.0, 99);
  EXPECT_NE(planOnGrid(grid, {1.0, 1.0}, {4.5, 3.0}).error.find("the goal (4.50, 3.00) is in an obstacle"),
            std::string::npos);
  EXPECT_NE(planOnGrid(grid, {7.0, 1.0}, {6.1, 3.0}).error.find("closer to one than the vehicle's clearance"),
            std::string::npos);
  EXPECT_NE(planOnGrid(grid, {1.0, 1.0}, {12.0, 3.0}).error.find("outside the map"), std::string::npos);
  EXPECT_NE(planOnGrid(grid, {1.0, 1.0}, {std::nan(""), 3.0}).error.find("finite"), std::string::npos);
}

TEST(GridPlannerTest, AnUnreachableGoalIsRefused)
{
  // A wall right across the hall.
  OccupancyView grid = hall();
  block(grid, 4.0, 0.0, 5.0, 6.0);
  const GridPlan plan = planOnGrid(grid, {1.0, 1.0}, {8.0, 1.0});
  EXPECT_TRUE(plan.points.empty());
  EXPECT_NE(plan.error.find("no free path from (1.00, 1.00) to the goal (8.00, 1.00)"), std::string::npos)
    << plan.error;
}

TEST(GridPlannerTest, AStartInsideTheMarginLeavesByTheNearestFreeCell)
{
  OccupancyView grid = hall();
  block(grid, 0.0, 0.0, 10.0, 0.5, 99);  // the vehicle stands 0.2 m inside the wall's margin
  const GridPlan plan = planOnGrid(grid, {3.0, 0.3}, {3.0, 4.0});
  ASSERT_EQ(plan.error, "");
  EXPECT_EQ(plan.points.front().y, 0.3);
  EXPECT_TRUE(keepsToFreeCells(grid, plan.points, 1)) << "after the first short leg out";
  EXPECT_NE(planOnGrid(grid, {3.0, 0.3}, {3.0, 4.0}, 0.1).error.find("is not in free space"), std::string::npos);
}

TEST(GridPlannerTest, RandomRackHallsGivePathsThatStayFree)
{
  // Property: whatever the layout, a path found keeps to free cells and ends at the goal.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(0.5, 9.5), y(0.5, 5.5);
  int found = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    OccupancyView grid = hall();
    for (int r = 0; r < 6; ++r)
    {
      const double x0 = x(random), y0 = y(random);
      block(grid, x0, y0, x0 + 0.4, y0 + 2.5);
    }
    const Point2 start{x(random), y(random)}, goal{x(random), y(random)};
    const GridPlan plan = planOnGrid(grid, start, goal, 0.0);
    if (!plan.error.empty())
      continue;
    ++found;
    EXPECT_TRUE(keepsToFreeCells(grid, plan.points)) << "trial " << trial;
    EXPECT_DOUBLE_EQ(plan.points.back().x, goal.x);
  }
  EXPECT_GT(found, 100);
}

/// The distance from p to the nearest cell that is not free, in m (centre to centre).
double clearanceAt(const OccupancyView& grid, const Point2& p)
{
  double best = 1e9;
  for (std::size_t j = 0; j < grid.height; ++j)
    for (std::size_t i = 0; i < grid.width; ++i)
      if (grid.data[j * grid.width + i] != 0)
        best = std::min(best, std::hypot((static_cast<double>(i) + 0.5) * grid.resolution - p.x,
                                         (static_cast<double>(j) + 0.5) * grid.resolution - p.y));
  return best;
}

TEST(GridPlannerTest, APathKeepsACushionWhereThereIsRoomAndSqueezesThroughWhereThereIsNone)
{
  // Round a rack's end the shortest path grazes the margin; with a cushion it keeps 0.2 m more.
  OccupancyView grid = hall();
  block(grid, 4.0, 0.0, 5.0, 4.5);
  const GridPlan bare = planOnGrid(grid, {2.0, 1.0}, {7.0, 1.0});
  const GridPlan cushioned = planOnGrid(grid, {2.0, 1.0}, {7.0, 1.0}, 0.5, 0.2);
  ASSERT_EQ(cushioned.error, "");
  for (std::size_t k = 1; k + 1 < cushioned.points.size(); ++k)
    EXPECT_GE(clearanceAt(grid, cushioned.points[k]), 0.2) << "corner " << k;
  EXPECT_LT(clearanceAt(grid, bare.points[1]), 0.15) << "without, the corner hugs the rack";
  // A gap of 0.3 m: no room for the cushion, still a way through.
  OccupancyView narrow = hall();
  block(narrow, 4.0, 0.0, 5.0, 2.85);
  block(narrow, 4.0, 3.15, 5.0, 6.0);
  const GridPlan squeezed = planOnGrid(narrow, {2.0, 1.0}, {7.0, 1.0}, 0.5, 0.2);
  ASSERT_EQ(squeezed.error, "");
  EXPECT_TRUE(keepsToFreeCells(narrow, squeezed.points));
}

TEST(GridPlannerTest, AMalformedGridIsNamed)
{
  OccupancyView grid = hall();
  grid.data.pop_back();
  EXPECT_NE(planOnGrid(grid, {1.0, 1.0}, {2.0, 2.0}).error.find("cells, not width x height"), std::string::npos);
  grid = hall();
  grid.resolution = 0.0;
  EXPECT_NE(planOnGrid(grid, {1.0, 1.0}, {2.0, 2.0}).error.find("resolution"), std::string::npos);
}

}  // namespace
}  // namespace agv_controller
