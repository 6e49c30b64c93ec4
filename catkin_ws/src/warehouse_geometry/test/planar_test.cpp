#include <gtest/gtest.h>

#include "warehouse_geometry/planar.h"

namespace warehouse_geometry
{
namespace
{
void expectPose(const Pose2& actual, const Pose2& expected)
{
  EXPECT_NEAR(actual.x, expected.x, 1e-12);
  EXPECT_NEAR(actual.y, expected.y, 1e-12);
  EXPECT_NEAR(wrapAngle(actual.yaw - expected.yaw), 0.0, 1e-12);
}

TEST(PlanarTest, WrapAngleLandsInTheHalfOpenInterval)
{
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI + 0.5), -M_PI + 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.25), -0.25, 1e-15);
  for (double a = -20.0; a < 20.0; a += 0.37)
  {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -M_PI);
    EXPECT_LE(w, M_PI);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * M_PI), 0.0, 1e-12);
  }
}

TEST(PlanarTest, PointArithmetic)
{
  const Point2 a{1.0, 2.0}, b{4.0, 6.0};
  EXPECT_DOUBLE_EQ(distance(a, b), 5.0);
  EXPECT_DOUBLE_EQ(dot(a, b), 16.0);
  EXPECT_DOUBLE_EQ(cross(a, b), -2.0);
  const Point2 c = a + 2.0 * (b - a);
  EXPECT_DOUBLE_EQ(c.x, 7.0);
  EXPECT_DOUBLE_EQ(c.y, 10.0);
}

TEST(PlanarTest, ComposeMovesInTheFirstPosesFrame)
{
  // A vehicle at (1, 2) facing +y; a point 1 m ahead of it and turned a quarter more faces -x at (1, 3).
  expectPose(compose({1.0, 2.0, M_PI / 2}, {1.0, 0.0, M_PI / 2}), {1.0, 3.0, M_PI});
}

TEST(PlanarTest, InverseAndBetweenUndoCompose)
{
  const Pose2 a{0.3, -1.2, 2.5}, b{-4.0, 0.7, -2.9};
  expectPose(compose(a, inverse(a)), {});
  expectPose(compose(inverse(a), a), {});
  expectPose(compose(a, between(a, b)), b);
  expectPose(poseAt(b.position(), b.yaw), b);
}

}  // namespace
}  // namespace warehouse_geometry
