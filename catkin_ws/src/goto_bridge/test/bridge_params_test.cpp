#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "goto_bridge/bridge_params.h"

namespace goto_bridge
{
namespace
{
BridgeParams validParams()
{
  BridgeParams p;
  p.link.vehicle_id = "agv_1";
  p.fleet_key_file = "/etc/goto/fleet.key";  // read by the Bridge, not by validate()
  return p;
}

template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(validParams(), change, field), "");
}

TEST(BridgeParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(validParams().validate(), "");
  BridgeParams any_port = validParams();
  any_port.link.port = 0;  // the scheduler's, read from port_param
  EXPECT_EQ(any_port.validate(), "");
  BridgeParams own_key = validParams();
  own_key.fleet_key_file = "";
  own_key.key_file = "/etc/goto/agv_1.key";  // what a real robot holds
  EXPECT_EQ(own_key.validate(), "");
}

TEST(BridgeParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  EXPECT_EQ(warehouse_params::configMismatches(GOTO_BRIDGE_CONFIG, BridgeParams()), std::vector<std::string>{});
}

TEST(BridgeParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.link.vehicle_id = ""; }, "vehicle_id");
  expectRejected([](auto& p) { p.link.host = ""; }, "host");
  expectRejected([](auto& p) { p.link.port = -1; }, "port");
  expectRejected([](auto& p) { p.link.port = 65536; }, "port");
  expectRejected(
    [](auto& p)
    {
      p.link.port = 0;
      p.port_param = "";
    },
    "port_param");
  expectRejected([](auto& p) { p.fleet_key_file = ""; }, "key_file");
  expectRejected([](auto& p) { p.key_file = "/etc/goto/agv_1.key"; }, "key_file");
  expectRejected([](auto& p) { p.link.heartbeat_period_s = 0.0; }, "heartbeat_period_s");
  expectRejected([](auto& p) { p.link.reconnect_min_s = 0.0; }, "reconnect_min_s");
  expectRejected([](auto& p) { p.link.reconnect_max_s = 0.1; }, "reconnect_max_s");
  expectRejected([](auto& p) { p.link.heartbeat_timeout_s = 0.5; }, "heartbeat_timeout_s");
  expectRejected([](auto& p) { p.pose_period_s = 0.0; }, "pose_period_s");
  expectRejected([](auto& p) { p.arrive_margin_m = -0.1; }, "arrive_margin_m");
  expectRejected([](auto& p) { p.poll_rate_hz = 0.0; }, "poll_rate_hz");
}

}  // namespace
}  // namespace goto_bridge
