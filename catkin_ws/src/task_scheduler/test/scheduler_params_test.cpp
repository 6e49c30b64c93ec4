#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <warehouse_params/config_check.h>

#include "task_scheduler/scheduler_params.h"

namespace task_scheduler
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(SchedulerParams(), change, field), "");
}

TEST(SchedulerParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  // report_time_tolerance_s is the node's own (SchedulerNodeParams).
  EXPECT_EQ(warehouse_params::configMismatches(TASK_SCHEDULER_CONFIG, SchedulerParams(), {"report_time_tolerance_s"}),
            std::vector<std::string>{});
}

TEST(SchedulerParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(SchedulerParams().validate(), "");
  SchedulerParams any_port = SchedulerParams();
  any_port.port = 0;  // the OS picks a free one: two systems on one host do not collide
  EXPECT_EQ(any_port.validate(), "");
}

TEST(SchedulerParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.supervisor = "optimistic"; }, "supervisor");
  expectRejected([](auto& p) { p.k_routes = 0; }, "k_routes");
  expectRejected([](auto& p) { p.address = ""; }, "address");
  expectRejected([](auto& p) { p.port = 70000; }, "port");
  expectRejected([](auto& p) { p.port = -1; }, "port");
  expectRejected([](auto& p) { p.heartbeat_timeout_s = 0.0; }, "heartbeat_timeout_s");
  expectRejected([](auto& p) { p.max_line_bytes = 10; }, "max_line_bytes");
  expectRejected([](auto& p) { p.max_connections = 0; }, "max_connections");
  expectRejected([](auto& p) { p.breakdown_timeout_s = -1.0; }, "breakdown_timeout_s");
  expectRejected([](auto& p) { p.breakdown_timeout_s = std::numeric_limits<double>::infinity(); },
                 "breakdown_timeout_s");
  expectRejected([](auto& p) { p.trapped_timeout_s = std::nan(""); }, "trapped_timeout_s");
  expectRejected([](auto& p) { p.tpg_orders = 0; }, "tpg_orders");
  expectRejected([](auto& p) { p.tpg_plans_max = -1; }, "tpg_plans_max");
  expectRejected([](auto& p) { p.tpg_retry_s = -0.5; }, "tpg_retry_s");
  expectRejected([](auto& p) { p.tpg_retry_above = -1; }, "tpg_retry_above");
  expectRejected([](auto& p) { p.tpg_retry_s = std::numeric_limits<double>::infinity(); }, "tpg_retry_s");
}

}  // namespace
}  // namespace task_scheduler
