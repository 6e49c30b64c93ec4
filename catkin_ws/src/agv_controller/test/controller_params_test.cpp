#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "agv_controller/controller_params.h"

namespace agv_controller
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(ControllerParams(), change, field), "");
}

TEST(ControllerParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  EXPECT_EQ(warehouse_params::configMismatches(AGV_CONTROLLER_CONFIG, ControllerParams()), std::vector<std::string>{});
}

TEST(ControllerParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(ControllerParams().validate(), "");
}

TEST(ControllerParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.max_speed = 0.0; }, "max_speed");
  expectRejected([](auto& p) { p.max_accel = -1.0; }, "max_accel");
  expectRejected([](auto& p) { p.max_yaw_rate = 0.0; }, "max_yaw_rate");
  expectRejected([](auto& p) { p.turn_in_place_angle = 4.0; }, "turn_in_place_angle");
  expectRejected([](auto& p) { p.bend_radius = 0.0; }, "bend_radius");
  expectRejected([](auto& p) { p.bend_radius = 1.0; }, "bend_radius");
  expectRejected([](auto& p) { p.lookahead = 0.0; }, "lookahead");
  expectRejected([](auto& p) { p.position_tolerance = 0.0; }, "position_tolerance");
  expectRejected([](auto& p) { p.heading_tolerance = -0.1; }, "heading_tolerance");
  expectRejected([](auto& p) { p.max_yaw_accel = 0.0; }, "max_yaw_accel");
  expectRejected([](auto& p) { p.max_lateral_accel = 0.0; }, "max_lateral_accel");
  expectRejected([](auto& p) { p.approach_speed = 2.0; }, "approach_speed");
  expectRejected([](auto& p) { p.min_yaw_rate = 0.0; }, "min_yaw_rate");
  expectRejected([](auto& p) { p.coarse_position_tolerance = 0.01; }, "coarse_position_tolerance");
  expectRejected([](auto& p) { p.max_reposition_attempts = -1; }, "max_reposition_attempts");
  expectRejected([](auto& p) { p.odom_trans_noise = -1.0; }, "odom_trans_noise");
  expectRejected([](auto& p) { p.odom_rot_noise = -1.0; }, "odom_rot_noise");
  expectRejected([](auto& p) { p.odom_rot_per_m_noise = -1.0; }, "odom_rot_per_m_noise");
  expectRejected([](auto& p) { p.min_fix_sigma = 0.0; }, "min_fix_sigma");
  expectRejected([](auto& p) { p.unknown_fix_sigma = 0.001; }, "unknown_fix_sigma");
  expectRejected([](auto& p) { p.fix_gate = -1.0; }, "fix_gate");
  expectRejected([](auto& p) { p.fix_gate_max_rejects = -1; }, "fix_gate_max_rejects");
  expectRejected([](auto& p) { p.odom_timeout_s = 0.0; }, "odom_timeout_s");
  expectRejected([](auto& p) { p.fix_timeout_s = 0.0; }, "fix_timeout_s");
  expectRejected([](auto& p) { p.lift_timeout_s = 0.0; }, "lift_timeout_s");
  expectRejected([](auto& p) { p.control_rate_hz = 0.5; }, "control_rate_hz");
  expectRejected([](auto& p) { p.map_frame = ""; }, "map_frame");
  expectRejected([](auto& p) { p.map_topic = ""; }, "map_topic");
  expectRejected([](auto& p) { p.move_base_cushion_m = -0.1; }, "move_base_cushion_m");
}

}  // namespace
}  // namespace agv_controller
