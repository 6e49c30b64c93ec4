#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "warehouse_status/status_params.h"

namespace warehouse_status
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(StatusParams(), change, field), "");
}

TEST(StatusParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(StatusParams().validate(), "");
}

TEST(StatusParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  EXPECT_EQ(warehouse_params::configMismatches(WAREHOUSE_STATUS_CONFIG, StatusParams()), std::vector<std::string>{});
}

TEST(StatusParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.progress_period_s = 0.0; }, "progress_period_s");
  expectRejected([](auto& p) { p.publish_period_s = -1.0; }, "publish_period_s");
  expectRejected([](auto& p) { p.production_delay_s = -1.0; }, "production_delay_s");
  expectRejected([](auto& p) { p.deadlock_timeout_s = 0.0; }, "deadlock_timeout_s");
}

}  // namespace
}  // namespace warehouse_status
