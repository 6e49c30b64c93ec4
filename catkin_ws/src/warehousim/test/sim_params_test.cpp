#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "warehousim/sim_params.h"

namespace warehousim
{
namespace
{
SimParams validParams()
{
  SimParams p;

  return p;
}

template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  SimParams p = validParams();
  change(p);
  const std::string error = p.validate();
  EXPECT_EQ(error.rfind(field + ":", 0), 0u) << "expected an error naming " << field << ", got '" << error << "'";
}

TEST(SimParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(validParams().validate(), "");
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
}

}  // namespace
}  // namespace warehousim
