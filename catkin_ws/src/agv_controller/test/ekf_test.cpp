#include <gtest/gtest.h>

#include <iostream>

#include "agv_controller/ekf.h"
#include "kinematic_model.h"

namespace agv_controller
{
namespace
{
double positionError(const Pose2& a, const Pose2& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// Drives a circle with odometry at 50 Hz and fixes at 5 Hz; returns the time after which the estimate
/// stays within 10 cm and 0.1 rad of the truth (about 5 sigma of one fix), or a negative number if it
/// never does. final_error: the RMS position error over the last 10 s.
double convergenceTime(Ekf& ekf, KinematicModel& model, double duration, double* final_error = nullptr)
{
  const double dt = 0.02;
  double converged_since = -1.0;
  double sq = 0.0;
  int count = 0;
  for (int i = 1; i * dt <= duration; ++i)
  {
    model.step({0.4, 0.3}, dt);
    ekf.predictOdom(model.odom);
    if (i % 10 == 0)
      ekf.updateFix(model.fix(), model.fixCovariance());
    const double error = positionError(ekf.pose(), model.truth);
    const bool close = error < 0.1 && std::abs(wrapAngle(ekf.pose().yaw - model.truth.yaw)) < 0.1;
    if (i * dt > duration - 10.0)
    {
      sq += error * error;
      ++count;
    }
    if (!close)
      converged_since = -1.0;
    else if (converged_since < 0.0)
      converged_since = i * dt;
  }
  if (final_error != nullptr)
    *final_error = count > 0 ? std::sqrt(sq / count) : 0.0;
  return converged_since;
}

TEST(EkfTest, ConvergesFromAWrongInitialPose)
{
  double worst = 0.0, worst_error = 0.0;
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
    KinematicModel model(seed, {2.0, 1.0, 3.0});
    Ekf ekf;
    ekf.predictOdom(model.odom);
    // 1.3 m and 1 rad off (across the +-pi seam), but honest about it.
    ekf.reset({3.0, 0.2, -2.3}, 1.5, 1.2);
    double final_error = 0.0;
    const double t = convergenceTime(ekf, model, 30.0, &final_error);
    ASSERT_GE(t, 0.0) << "seed " << seed << " never converged";
    EXPECT_LT(t, 5.0) << "seed " << seed;
    // Better than one fix (2 cm sigma per axis: 2.8 cm RMS in the plane): odometry and fixes fused.
    EXPECT_LT(final_error, 0.02) << "seed " << seed;
    worst = std::max(worst, t);
    worst_error = std::max(worst_error, final_error);
  }
  std::cout << "[ figures  ] EKF convergence from 1.3 m / 1 rad off: worst " << worst
            << " s (10 seeds); then RMS position error <= " << worst_error << " m (fix sigma 0.02 m)\n";
  RecordProperty("ekf_convergence_worst_s", std::to_string(worst));
}

TEST(EkfTest, OverconfidentWrongStartStillConverges)
{
  // The covariance claims 1 cm while the pose is 0.5 m off: the fixes still pull it in, more slowly.
  KinematicModel model(7, {0.0, 0.0, 0.0});
  Ekf ekf;
  ekf.predictOdom(model.odom);
  ekf.reset({0.5, -0.3, 0.2}, 0.01, 0.01);
  const double t = convergenceTime(ekf, model, 60.0);
  EXPECT_GE(t, 0.0);
  std::cout << "[ figures  ] EKF convergence from 0.6 m off claiming 1 cm: " << t << " s\n";
}

TEST(EkfTest, FirstFixInitialises)
{
  Ekf ekf;
  EXPECT_FALSE(ekf.initialised());
  ekf.predictOdom({5.0, 5.0, 1.0});
  ASSERT_EQ(ekf.updateFix({1.0, 2.0, 0.5}, Eigen::Matrix3d::Identity() * 0.01), Ekf::FixResult::Fused);
  EXPECT_TRUE(ekf.initialised());
  EXPECT_DOUBLE_EQ(ekf.pose().x, 1.0);
  EXPECT_DOUBLE_EQ(ekf.pose().y, 2.0);
}

TEST(EkfTest, MapToOdomPlacesTheOdometryPoseAtTheEstimate)
{
  Ekf ekf;
  ekf.predictOdom({1.0, -2.0, 0.7});
  ekf.updateFix({4.0, 3.0, -2.0}, Eigen::Matrix3d::Identity() * 0.01);
  const Pose2 placed = compose(ekf.mapToOdom(), ekf.lastOdom());
  EXPECT_NEAR(placed.x, 4.0, 1e-9);
  EXPECT_NEAR(placed.y, 3.0, 1e-9);
  EXPECT_NEAR(wrapAngle(placed.yaw + 2.0), 0.0, 1e-9);
}

TEST(EkfTest, YawAcrossThePiSeamDoesNotJump)
{
  Ekf ekf;
  ekf.predictOdom({0.0, 0.0, 0.0});
  ekf.reset({0.0, 0.0, M_PI - 0.01}, 0.1, 0.1);
  // A fix just across the seam: the estimate moves a little, not by 2 pi.
  ekf.updateFix({0.0, 0.0, -M_PI + 0.01}, Eigen::Matrix3d::Identity() * 0.01);
  EXPECT_LT(std::abs(wrapAngle(ekf.pose().yaw - M_PI)), 0.011);
}

TEST(EkfTest, AZeroCovarianceMeansUnknownNotExact)
{
  // A driver that leaves the covariance at zero: the fix is weighted with unknown_fix_sigma, so one
  // fix moves a 5 cm-sure estimate about half-way, not all the way.
  EkfNoise noise;
  Ekf ekf(noise);
  ekf.reset({0.0, 0.0, 0.0}, noise.unknown_fix_sigma_m, noise.unknown_fix_sigma_rad);
  ASSERT_EQ(ekf.updateFix({0.1, 0.0, 0.1}, Eigen::Matrix3d::Zero()), Ekf::FixResult::Fused);
  EXPECT_NEAR(ekf.pose().x, 0.05, 1e-6);
  EXPECT_NEAR(ekf.pose().yaw, 0.05, 1e-6);
}

TEST(EkfTest, AnOutlierIsIgnoredAndOutliersThatAgreeRelocalise)
{
  EkfNoise noise;
  Ekf ekf(noise);
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.02 * 0.02;
  ekf.reset({1.0, 1.0, 0.0}, 0.02, 0.02);
  // A glitch of the positioning system, 2 m off: ignored.
  EXPECT_EQ(ekf.updateFix({3.0, 1.0, 0.0}, cov), Ekf::FixResult::Outlier);
  EXPECT_DOUBLE_EQ(ekf.pose().x, 1.0);
  EXPECT_EQ(ekf.updateFix({1.01, 1.0, 0.0}, cov), Ekf::FixResult::Fused);
  EXPECT_EQ(ekf.rejects(), 0);
  // The vehicle was pushed 2 m: fixes that agree with each other are believed at the third.
  EXPECT_EQ(ekf.updateFix({3.0, 1.0, 0.0}, cov), Ekf::FixResult::Outlier);
  EXPECT_EQ(ekf.updateFix({3.01, 0.99, 0.0}, cov), Ekf::FixResult::Outlier);
  EXPECT_EQ(ekf.rejects(), 2);
  EXPECT_EQ(ekf.updateFix({2.99, 1.0, 0.01}, cov), Ekf::FixResult::Relocalised);
  EXPECT_DOUBLE_EQ(ekf.pose().x, 2.99);
  EXPECT_EQ(ekf.rejects(), 0);
}

TEST(EkfTest, OutliersThatDisagreeRelocaliseOnlyAfterTheLongRun)
{
  EkfNoise noise;
  Ekf ekf(noise);
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.02 * 0.02;
  ekf.reset({1.0, 1.0, 0.0}, 0.02, 0.02);
  // Glitches all over the place: no two in a row agree, so none of them is believed...
  const Pose2 glitches[] = {{3.0, 1.0, 0.0}, {1.0, 3.0, 0.0}, {-1.0, 1.0, 0.0}, {1.0, 1.0, 1.5}};
  for (int i = 0; i < noise.fix_gate_max_rejects; ++i)
    EXPECT_EQ(ekf.updateFix(glitches[i % 4], cov), Ekf::FixResult::Outlier) << i;
  EXPECT_DOUBLE_EQ(ekf.pose().x, 1.0);
  // ...until fix_gate_max_rejects of them say the estimate cannot be trusted either.
  EXPECT_EQ(ekf.updateFix({5.0, 5.0, 0.0}, cov), Ekf::FixResult::Relocalised);
  EXPECT_DOUBLE_EQ(ekf.pose().x, 5.0);
  // With the agreement rule off, agreeing outliers wait for the long run as well.
  EkfNoise off = noise;
  off.fix_agree_count = 0;
  Ekf plain(off);
  plain.reset({1.0, 1.0, 0.0}, 0.02, 0.02);
  for (int i = 0; i < off.fix_gate_max_rejects; ++i)
    EXPECT_EQ(plain.updateFix({3.0, 1.0, 0.0}, cov), Ekf::FixResult::Outlier) << i;
  EXPECT_EQ(plain.updateFix({3.0, 1.0, 0.0}, cov), Ekf::FixResult::Relocalised);
}

TEST(EkfTest, OutliersAgreeOnceMovedOnByTheOdometry)
{
  // The estimate is 0.5 m off to the side; the vehicle drives on at 1 m per fix. The fixes lie far apart, but each
  // moved on by the odometry since it came lands on the next: they agree.
  EkfNoise noise;
  Ekf ekf(noise);
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.02 * 0.02;
  ekf.predictOdom({0.0, 0.0, 0.0});
  ekf.reset({0.0, 0.5, 0.0}, 0.02, 0.02);
  for (int i = 1; i <= 3; ++i)
  {
    ekf.predictOdom({1.0 * i, 0.0, 0.0});
    const Ekf::FixResult result = ekf.updateFix({1.0 * i, 0.0, 0.0}, cov);
    EXPECT_EQ(result, i < 3 ? Ekf::FixResult::Outlier : Ekf::FixResult::Relocalised) << i;
  }
  EXPECT_NEAR(ekf.pose().y, 0.0, 1e-9);
  // Fixes that stand still while the odometry says the vehicle drives 1 m each time do not agree.
  Ekf other(noise);
  other.predictOdom({0.0, 0.0, 0.0});
  other.reset({0.0, 0.5, 0.0}, 0.02, 0.02);
  for (int i = 1; i <= 3; ++i)
  {
    other.predictOdom({1.0 * i, 0.0, 0.0});
    EXPECT_EQ(other.updateFix({0.0, -1.0, 0.0}, cov), Ekf::FixResult::Outlier) << i;
  }
}

TEST(EkfTest, UnusableFixesAreIgnored)
{
  Ekf ekf;
  ekf.reset({1.0, 1.0, 0.0}, 0.1, 0.1);
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(0, 0) = std::nan("");
  EXPECT_EQ(ekf.updateFix({5.0, 5.0, 0.0}, bad), Ekf::FixResult::Unusable);
  bad = -Eigen::Matrix3d::Identity();
  EXPECT_EQ(ekf.updateFix({5.0, 5.0, 0.0}, bad), Ekf::FixResult::Unusable);
  EXPECT_EQ(ekf.updateFix({std::nan(""), 5.0, 0.0}, Eigen::Matrix3d::Identity()), Ekf::FixResult::Unusable);
  EXPECT_DOUBLE_EQ(ekf.pose().x, 1.0);
}

}  // namespace
}  // namespace agv_controller
