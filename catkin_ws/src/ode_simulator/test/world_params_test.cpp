#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "ode_simulator/world_params.h"

namespace ode_simulator
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(WorldParams(), change, field), "");
}

TEST(WorldParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  EXPECT_EQ(warehouse_params::configMismatches(ODE_SIMULATOR_CONFIG, WorldParams()), std::vector<std::string>{});
}

TEST(WorldParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(WorldParams().validate(), "");
}

TEST(WorldParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.step_s = 0.0; }, "step_s");
  expectRejected([](auto& p) { p.real_time_factor = -1.0; }, "real_time_factor");
  expectRejected([](auto& p) { p.chassis_mass_kg = 0.0; }, "chassis_mass_kg");
  expectRejected([](auto& p) { p.wheel_radius_m = 0.0; }, "wheel_radius_m");
  expectRejected([](auto& p) { p.max_wheel_speed = 0.0; }, "max_wheel_speed");
  expectRejected([](auto& p) { p.wheel_torque_nm = 0.0; }, "wheel_torque_nm");
  expectRejected([](auto& p) { p.pallet_mass_kg = -1.0; }, "pallet_mass_kg");
  expectRejected([](auto& p) { p.production_delay_s = -1.0; }, "production_delay_s");
  expectRejected([](auto& p) { p.pose_fix_rate_hz = 0.0; }, "pose_fix_rate_hz");
  expectRejected([](auto& p) { p.pose_fix_noise_m = -0.1; }, "pose_fix_noise_m");
  expectRejected([](auto& p) { p.wheel_track_m = 0.7; }, "wheel_track_m");
  expectRejected([](auto& p) { p.wheel_friction = 0.0; }, "wheel_friction");
  expectRejected([](auto& p) { p.lift_time_s = -1.0; }, "lift_time_s");
  expectRejected([](auto& p) { p.lift_tolerance_m = 0.0; }, "lift_tolerance_m");
  expectRejected([](auto& p) { p.truck_tolerance_m = 0.0; }, "truck_tolerance_m");
  expectRejected([](auto& p) { p.pallet_length_m = 0.0; }, "pallet_length_m");
  expectRejected([](auto& p) { p.pallet_width_m = -1.0; }, "pallet_width_m");
  expectRejected([](auto& p) { p.wall_height_m = 0.0; }, "wall_height_m");
  expectRejected([](auto& p) { p.laser_beams = 0; }, "laser_beams");
  expectRejected([](auto& p) { p.laser_fov_rad = 7.0; }, "laser_fov_rad");
  expectRejected([](auto& p) { p.laser_range_m = 0.0; }, "laser_range_m");
  expectRejected([](auto& p) { p.laser_rate_hz = 0.0; }, "laser_rate_hz");
  expectRejected([](auto& p) { p.odom_rate_hz = 10.0; }, "odom_rate_hz");
  expectRejected([](auto& p) { p.cmd_vel_timeout_s = 0.0; }, "cmd_vel_timeout_s");
  expectRejected([](auto& p) { p.solver_iterations = 0; }, "solver_iterations");
}

}  // namespace
}  // namespace ode_simulator
