#include "map_processing/clearance_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace map_processing
{
namespace
{
Polygon rectangle(double x0, double y0, double x1, double y1)
{
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Distance from cell (i, j) to the nearest blocked cell or to the outside of the grid, in cells.
double bruteForce(const std::vector<std::uint8_t>& blocked, int width, int height, int i, int j)
{
  if (blocked[j * width + i])
    return 0.0;
  double best = std::min(std::min(i + 1, width - i), std::min(j + 1, height - j));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (blocked[y * width + x])
        best = std::min(best, std::hypot(x - i, y - j));
  return best;
}

TEST(ClearanceGrid, DistanceTransformMatchesBruteForce)
{
  std::mt19937 random(7);
  struct Case
  {
    int width, height;
    double density;
  };
  for (const Case c : {Case{37, 23, 0.08}, Case{23, 41, 0.02}, Case{30, 30, 0.4}, Case{1, 15, 0.1}, Case{19, 1, 0.1},
                       Case{25, 17, 0.0}})
  {
    std::bernoulli_distribution coin(c.density);
    std::vector<std::uint8_t> blocked(c.width * c.height);
    for (auto& cell : blocked)
      cell = coin(random);
    const double resolution = 0.05;
    const ClearanceGrid grid(c.width, c.height, resolution, {-1.0, 2.0}, blocked);
    for (int j = 0; j < c.height; ++j)
      for (int i = 0; i < c.width; ++i)
        ASSERT_NEAR(grid.clearance(i, j), resolution * bruteForce(blocked, c.width, c.height, i, j), 1e-5)
          << c.width << "x" << c.height << " cell " << i << "," << j;
  }
}

TEST(ClearanceGrid, RasterisesRoomsObstaclesAndWalls)
{
  Floorplan plan;
  plan.rooms = {rectangle(0, 0, 10, 4)};
  plan.obstacles = {rectangle(6, 1, 7, 3)};
  plan.wall_lines = {{{3.0, 0.0}, {3.0, 2.0}}};  // thinner than a cell
  const ClearanceGrid grid(plan, 0.1);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.1);
  EXPECT_EQ(grid.width(), 104);  // 10 m plus a border of two cells each side
  EXPECT_EQ(grid.height(), 44);
  EXPECT_NEAR(grid.origin().x, -0.2, 1e-12);
  EXPECT_NEAR(grid.origin().y, -0.2, 1e-12);
  EXPECT_EQ(grid.cells(), 104u * 44u);

  auto blockedAt = [&grid](double x, double y)
  {
    int i = 0;
    int j = 0;
    EXPECT_TRUE(grid.cellOf({x, y}, i, j));
    return grid.blocked(i, j);
  };
  EXPECT_TRUE(blockedAt(-0.1, 2.0));  // border, outside the room
  EXPECT_FALSE(blockedAt(1.0, 2.0));
  EXPECT_TRUE(blockedAt(6.5, 2.0));   // obstacle
  EXPECT_TRUE(blockedAt(3.0, 1.0));   // wall line
  EXPECT_FALSE(blockedAt(3.0, 3.0));  // past the wall's end
  EXPECT_TRUE(grid.blocked(-1, 0));   // outside the grid
  EXPECT_DOUBLE_EQ(grid.clearance(-1, 0), 0.0);

  // Room centre between x = 3 (wall end at y = 2) and the obstacle: about 2 m to the top and bottom walls.
  EXPECT_NEAR(grid.clearanceAt({1.5, 2.0}), 1.5, 0.11);
  EXPECT_NEAR(grid.clearanceAt({8.5, 2.0}), 1.5, 0.11);  // 1.5 to the obstacle and to the right wall
  EXPECT_LT(grid.clearanceAt({3.2, 1.0}), 0.25);
  EXPECT_DOUBLE_EQ(grid.clearanceAt({-5.0, 2.0}), 0.0);
  EXPECT_DOUBLE_EQ(grid.clearanceAt({std::nan(""), 2.0}), 0.0);
}

TEST(ClearanceGrid, ClearanceAtInterpolatesCellCentres)
{
  Floorplan plan;
  plan.rooms = {rectangle(0, 0, 6, 6)};
  const ClearanceGrid grid(plan, 0.1);
  for (int i : {5, 17, 30})
    for (int j : {8, 29})
      EXPECT_NEAR(grid.clearanceAt(grid.cellCenter(i, j)), grid.clearance(i, j), 1e-9);
  const Point2 a = grid.cellCenter(10, 10);
  const Point2 b = grid.cellCenter(11, 10);
  EXPECT_NEAR(grid.clearanceAt(0.5 * (a + b)), 0.5 * (grid.clearance(10, 10) + grid.clearance(11, 10)), 1e-9);
}

TEST(ClearanceGrid, SegmentClear)
{
  Floorplan plan;
  plan.rooms = {rectangle(0, 0, 20, 4)};
  plan.wall_lines = {{{10.0, 0.0}, {10.0, 4.0}}};
  const ClearanceGrid grid(plan, 0.05);
  EXPECT_TRUE(grid.segmentClear({1, 2}, {9, 2}, 0.5));
  EXPECT_FALSE(grid.segmentClear({1, 2}, {9, 2}, 2.5));   // the corridor is only 4 m wide
  EXPECT_FALSE(grid.segmentClear({5, 2}, {15, 2}, 0.1));  // through the wall
  EXPECT_TRUE(grid.segmentClear({3, 2}, {3, 2}, 1.0));    // a point
  Point2 where;
  EXPECT_LT(grid.segmentMinClearance({5, 2}, {15, 2}, &where), 0.05);
  EXPECT_NEAR(where.x, 10.0, 0.1);

  // Never accepted while a point in between dips below: check finely along accepted segments.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(0.0, 20.0);
  std::uniform_real_distribution<double> y(0.0, 4.0);
  for (int trial = 0; trial < 300; ++trial)
  {
    const Point2 a{x(random), y(random)};
    const Point2 b{x(random), y(random)};
    if (!grid.segmentClear(a, b, 0.4))
      continue;
    for (int s = 0; s <= 1000; ++s)
      ASSERT_GE(grid.clearanceAt(a + (s / 1000.0) * (b - a)), 0.4 - 1e-6);
  }
}

TEST(ClearanceGrid, Occupancy)
{
  Floorplan plan;
  plan.rooms = {rectangle(0, 0, 4, 4)};
  const ClearanceGrid grid(plan, 0.1);
  const std::vector<std::int8_t> data = grid.occupancy(0.5);
  ASSERT_EQ(data.size(), grid.cells());
  EXPECT_EQ(data[0], 100);
  int i = 0;
  int j = 0;
  ASSERT_TRUE(grid.cellOf({0.2, 2.0}, i, j));
  EXPECT_EQ(data[j * grid.width() + i], 99);
  ASSERT_TRUE(grid.cellOf({2.0, 2.0}, i, j));
  EXPECT_EQ(data[j * grid.width() + i], 0);
  EXPECT_EQ(grid.occupancy()[j * grid.width() + i], 0);
}

TEST(ClearanceGrid, HugeCoordinatesAreClippedNotIndexed)
{
  // Issue 13, finding 3: an obstacle "Rect 36 5 1e300 7" segfaulted the rasterisation (a cast of
  // 1e300 to int). The floorplan reader refuses it now; the grid copes with it on its own too.
  Floorplan plan;
  plan.source = "huge.mif";
  plan.rooms = {rectangle(0, 0, 40, 10)};
  plan.obstacles = {rectangle(36, 5, 1e300, 7), rectangle(-1e300, -1e300, 2, 2)};
  plan.wall_lines = {{{20, -1e300}, {20, 1e300}}};
  const ClearanceGrid grid(plan, 0.1);
  const auto blockedAt = [&](double x, double y)
  {
    int i = 0;
    int j = 0;
    EXPECT_TRUE(grid.cellOf({x, y}, i, j));
    return grid.blocked(i, j);
  };
  EXPECT_TRUE(blockedAt(37.0, 6.0)) << "the part of the obstacle on the floor";
  EXPECT_FALSE(blockedAt(34.0, 6.0));
  EXPECT_TRUE(blockedAt(1.0, 1.0));
  EXPECT_TRUE(blockedAt(20.0, 4.85)) << "the wall line, clipped to the grid";
  EXPECT_FALSE(blockedAt(10.0, 5.0));
}

TEST(ClearanceGrid, TheCellCountIsBoundedWithAnErrorNamingTheMap)
{
  Floorplan plan;
  plan.source = "big.mif";
  plan.rooms = {rectangle(0, 0, 1000, 1000)};
  try
  {
    ClearanceGrid(plan, 0.05, 1000000);
    FAIL() << "a grid of 400 million cells was allocated";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("floorplan big.mif needs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than the limit of 1000000"), std::string::npos) << e.what();
  }
  plan.rooms = {rectangle(0, 0, 1e300, 10)};
  EXPECT_THROW(ClearanceGrid(plan, 0.05), std::invalid_argument);
  plan.rooms = {rectangle(0, 0, 10, 10)};
  EXPECT_EQ(ClearanceGrid(plan, 0.5, 1000).cells(), 24u * 24u);
}

TEST(ClearanceGrid, RejectsBadInput)
{
  Floorplan empty;
  EXPECT_THROW(ClearanceGrid(empty, 0.05), std::invalid_argument);
  Floorplan plan;
  plan.rooms = {rectangle(0, 0, 4, 4)};
  EXPECT_THROW(ClearanceGrid(plan, 0.0), std::invalid_argument);
  EXPECT_THROW(ClearanceGrid(3, 3, 0.1, {}, std::vector<std::uint8_t>(8)), std::invalid_argument);
  const ClearanceGrid none;
  EXPECT_EQ(none.cells(), 0u);
  EXPECT_DOUBLE_EQ(none.clearanceAt({0, 0}), 0.0);
}

}  // namespace
}  // namespace map_processing
