#include <gtest/gtest.h>

#include <cmath>

#include "agv_controller/controller.h"
#include "agv_controller/odom_history.h"

namespace agv_controller
{
namespace
{
TEST(OdomHistoryTest, InterpolatesBetweenReadingsAndKeepsTheLatestAfterThem)
{
  OdomHistory history(2.0);
  EXPECT_FALSE(history.at(0.0));
  history.add(1.0, {0.0, 0.0, 3.0});
  history.add(1.1, {0.1, 0.2, -3.0});  // across the pi seam
  const auto mid = history.at(1.05);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->x, 0.05, 1e-9);
  EXPECT_NEAR(mid->y, 0.1, 1e-9);
  EXPECT_NEAR(std::abs(mid->yaw), M_PI, 0.01);
  EXPECT_NEAR(history.at(5.0)->x, 0.1, 1e-12);
  EXPECT_FALSE(history.at(0.9));
}

TEST(OdomHistoryTest, ForgetsWhatIsOlderThanItsSpanAndRestartsWhenTheClockDoes)
{
  OdomHistory history(2.0);
  for (int i = 0; i <= 100; ++i)
    history.add(0.1 * i, {0.01 * i, 0.0, 0.0});
  EXPECT_FALSE(history.at(7.0));
  EXPECT_NEAR(history.at(8.05)->x, 0.805, 1e-9);
  history.add(1.0, {5.0, 0.0, 0.0});  // the clock went back
  EXPECT_FALSE(history.at(0.99));
  EXPECT_NEAR(history.at(1.0)->x, 5.0, 1e-12);
}

TEST(ControllerTest, ALateFixIsFusedAtItsStampNotWhenItArrives)
{
  // Turning in place at 1 rad/s, odometry exact, each fix arriving 0.15 s after it was taken (a loaded machine).
  // Fused as of its arrival it would pull the estimate 0.15 rad back, and the fixes after it would be refused as
  // outliers while the vehicle drives on with its heading wrong.
  Controller controller{ControllerParams()};
  const double dt = 0.02, delay = 0.15, rate = 1.0;
  controller.odometry(0.0, Pose2(), 0.0);
  controller.poseFix(0.0, Pose2(), Eigen::Matrix3d::Identity() * 4e-4, 0.0);
  double worst = 0.0;
  int fused = 0;
  for (int i = 1; i <= 300; ++i)
  {
    const double t = i * dt;
    const double yaw = std::min(rate * t, 1.5);  // turns 1.5 rad, then stands
    controller.odometry(t, {0.0, 0.0, yaw}, t);
    if (i % 25 == 0 && t > delay)
    {
      const double taken = t - delay;
      const double then = std::min(rate * taken, 1.5);
      fused +=
        controller.poseFix(t, {0.0, 0.0, then}, Eigen::Matrix3d::Identity() * 4e-4, taken) == Ekf::FixResult::Fused;
    }
    worst = std::max(worst, std::abs(wrapAngle(controller.pose().yaw - yaw)));
  }
  EXPECT_EQ(fused, 12);
  EXPECT_LT(worst, 0.01);
  // One taken before the odometry kept is refused as stale.
  EXPECT_EQ(controller.poseFix(6.0, Pose2(), Eigen::Matrix3d::Identity() * 4e-4, 1.0), Ekf::FixResult::Stale);
}

}  // namespace
}  // namespace agv_controller
