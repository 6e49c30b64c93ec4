#include <gtest/gtest.h>

#include "agv_controller/controller_params.h"

namespace agv_controller
{
namespace
{
ControllerParams validParams()
{
  ControllerParams p;

  return p;
}

template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  ControllerParams p = validParams();
  change(p);
  const std::string error = p.validate();
  EXPECT_EQ(error.rfind(field + ":", 0), 0u) << "expected an error naming " << field << ", got '" << error << "'";
}

TEST(ControllerParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(validParams().validate(), "");
}

TEST(ControllerParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.max_speed = 0.0; }, "max_speed");
  expectRejected([](auto& p) { p.max_accel = -1.0; }, "max_accel");
  expectRejected([](auto& p) { p.max_yaw_rate = 0.0; }, "max_yaw_rate");
  expectRejected([](auto& p) { p.turn_in_place_angle = 4.0; }, "turn_in_place_angle");
  expectRejected([](auto& p) { p.lookahead = 0.0; }, "lookahead");
  expectRejected([](auto& p) { p.position_tolerance = 0.0; }, "position_tolerance");
  expectRejected([](auto& p) { p.heading_tolerance = -0.1; }, "heading_tolerance");
}

}  // namespace
}  // namespace agv_controller
