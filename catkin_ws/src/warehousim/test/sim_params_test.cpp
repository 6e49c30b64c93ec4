#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <warehouse_params/config_check.h>

#include "warehousim/sim_params.h"

namespace warehousim
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(SimParams(), change, field), "");
}

TEST(SimParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(SimParams().validate(), "");
}

TEST(SimParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.speed = 0.0; }, "speed");
  expectRejected([](auto& p) { p.speed = std::numeric_limits<double>::infinity(); }, "speed");
  expectRejected([](auto& p) { p.speed = std::nan(""); }, "speed");
  expectRejected([](auto& p) { p.lift_up_s = std::numeric_limits<double>::infinity(); }, "lift_up_s");
  expectRejected([](auto& p) { p.yaw_rate = 0.0; }, "yaw_rate");
  expectRejected([](auto& p) { p.lift_up_s = -1.0; }, "lift_up_s");
  expectRejected([](auto& p) { p.lift_down_s = -1.0; }, "lift_down_s");
  expectRejected([](auto& p) { p.production_delay_s = -1.0; }, "production_delay_s");
  expectRejected([](auto& p) { p.deadlock_timeout_s = 0.0; }, "deadlock_timeout_s");
  expectRejected([](auto& p) { p.step_s = 0.0; }, "step_s");
  expectRejected([](auto& p) { p.step_s = 1e-12; }, "step_s");  // would round to no time at all
  expectRejected([](auto& p) { p.vehicle_length = 0.0; }, "vehicle_length");
  expectRejected([](auto& p) { p.vehicle_width = -1.0; }, "vehicle_width");
  expectRejected([](auto& p) { p.following_gap = -1.0; }, "following_gap");
  expectRejected([](auto& p) { p.turn_threshold = 0.0; }, "turn_threshold");
  expectRejected([](auto& p) { p.accel = -0.5; }, "accel");
  expectRejected([](auto& p) { p.yaw_accel = std::numeric_limits<double>::infinity(); }, "yaw_accel");
  expectRejected([](auto& p) { p.bend_angle = 1.0; }, "bend_angle");  // above turn_threshold
  expectRejected([](auto& p) { p.bend_speed = 0.6; }, "bend_speed");  // above speed
  expectRejected([](auto& p) { p.approach_speed = 0.0; }, "approach_speed");
}

TEST(SimParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  // The drift this guards against: the yaml set seed, the footprint, following_gap and turn_threshold, and the
  // node read none of them.
  EXPECT_EQ(warehouse_params::configMismatches(WAREHOUSIM_CONFIG, SimParams()), std::vector<std::string>{});
}

TEST(SimParamsTest, TheCalibratedProfileLoadsAndModelsThePhysicalVehicle)
{
  // What tools/calibrate.py writes: it must load as it stands, and turn the physical model on.
  SimParams p;
  loadParamsFile(WAREHOUSIM_CALIBRATED, p);
  EXPECT_GT(p.accel, 0.0);
  EXPECT_GT(p.yaw_accel, 0.0);
  EXPECT_GT(p.bend_speed, 0.0);
  EXPECT_GT(p.lift_up_s, SimParams().lift_up_s);
  EXPECT_LE(p.speed, SimParams().speed);
}

}  // namespace
}  // namespace warehousim
