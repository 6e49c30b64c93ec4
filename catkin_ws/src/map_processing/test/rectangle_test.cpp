// Oriented rectangles: gaps and overlaps by hand, and against a brute-force distance of sampled outlines.
#include "map_processing/rectangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace map_processing
{
namespace
{
/// Points at most 1 cm apart along the outline (sides up to 2 m).
std::vector<Point2> outline(const Rectangle& r)
{
  const std::array<Point2, 4> c = corners(r);
  std::vector<Point2> out;
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 200; ++k)
      out.push_back(c[i] + (k / 200.0) * (c[(i + 1) % 4] - c[i]));
  return out;
}

double sampledGap(const Rectangle& a, const Rectangle& b)
{
  double best = 1e300;
  for (const Point2& p : outline(a))
    for (const Point2& q : outline(b))
      best = std::min(best, distance(p, q));
  return best;
}

TEST(RectangleTest, GapsAndOverlapsByHand)
{
  const Rectangle a = rectangleAt({0, 0}, 0.0, 2.0, 1.0);
  EXPECT_NEAR(rectangleGap(a, rectangleAt({3, 0}, 0.0, 2.0, 1.0)), 1.0, 1e-12);
  EXPECT_NEAR(rectangleGap(a, rectangleAt({0, 2}, M_PI / 2, 2.0, 1.0)), 0.5, 1e-12) << "turned: 1 m long across";
  EXPECT_NEAR(rectangleGap(a, rectangleAt({3, 2}, 0.0, 2.0, 1.0)), std::hypot(1.0, 1.0), 1e-12) << "corner to corner";
  EXPECT_EQ(rectangleGap(a, rectangleAt({1, 0.5}, 0.3, 2.0, 1.0)), 0.0);
  EXPECT_TRUE(rectanglesOverlap(a, rectangleAt({1, 0.5}, 0.3, 2.0, 1.0)));
  // Touching edges: no gap, and no overlap either.
  const Rectangle touching = rectangleAt({2, 0}, 0.0, 2.0, 1.0);
  EXPECT_EQ(rectangleGap(a, touching), 0.0);
  EXPECT_FALSE(rectanglesOverlap(a, touching));
  EXPECT_FALSE(rectanglesOverlap(a, rectangleAt({10, 0}, 1.0, 2.0, 1.0))) << "far apart";
  // A diamond reaching into the rectangle only at its corner.
  EXPECT_TRUE(rectanglesOverlap(a, rectangleAt({1.6, 0.0}, M_PI / 4, 1.0, 1.0)));
  EXPECT_EQ(corners(a)[0].x, 1.0);
  EXPECT_EQ(corners(a)[0].y, 0.5) << "front left first";
}

TEST(RectangleTest, GapMatchesSampledOutlinesAndOverlapMeansNoGap)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> place(-3.0, 3.0), size(0.1, 2.0), turn(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k)
  {
    const Rectangle a = rectangleAt({place(rng), place(rng)}, turn(rng), size(rng), size(rng));
    const Rectangle b = rectangleAt({place(rng), place(rng)}, turn(rng), size(rng), size(rng));
    const double gap = rectangleGap(a, b);
    EXPECT_DOUBLE_EQ(gap, rectangleGap(b, a)) << k;
    if (rectanglesOverlap(a, b))
    {
      EXPECT_EQ(gap, 0.0) << k;
    }
    else if (gap > 0.0)
    {
      EXPECT_NEAR(gap, sampledGap(a, b), 0.01) << k;
    }
  }
}

TEST(RectangleTest, WrapAngleIsInMinusPiExclusivePiInclusive)
{
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrapAngle(2.0 * M_PI + 0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrapAngle(-2.0 * M_PI - 0.5), -0.5);
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(3.0 * M_PI), M_PI);
}

}  // namespace
}  // namespace map_processing
