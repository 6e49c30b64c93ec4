#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "mission_planner/planner_params.h"

namespace mission_planner
{
namespace
{
template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  EXPECT_EQ(warehouse_params::refusalMismatch(PlannerParams(), change, field), "");
}

TEST(PlannerParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  // The node's own three (PlannerNodeParams) beside the struct's.
  EXPECT_EQ(warehouse_params::configMismatches(MISSION_PLANNER_CONFIG, PlannerParams(),
                                               {"scenario_dir", "fleet_wait_s", "accepted_orders_file"}),
            std::vector<std::string>{});
}

TEST(PlannerParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(PlannerParams().validate(), "");
}

TEST(PlannerParamsTest, InvalidFieldsAreNamed)
{
  expectRejected([](auto& p) { p.method = "hungarian"; }, "method");
  expectRejected([](auto& p) { p.release = "never"; }, "release");
  expectRejected([](auto& p) { p.sa_temperature = 0.0; }, "sa_temperature");
  expectRejected([](auto& p) { p.sa_cooling = 1.0; }, "sa_cooling");
  expectRejected([](auto& p) { p.sa_iterations = -1; }, "sa_iterations");
  expectRejected([](auto& p) { p.max_pallets_per_order = 0; }, "max_pallets_per_order");
}

TEST(PlannerParamsTest, TheNodeRefusesDeliveriesWithoutALoadingOrder)
{
  PlannerParams p;
  p.release = "unordered";
  EXPECT_EQ(p.validate(), "");  // a batch run's (warehousim --mapd)
  EXPECT_EQ(p.validateForNode().rfind("release: unordered is for warehousim's batch runs", 0), 0u);
  p.release = "on_pickup";
  EXPECT_EQ(p.validateForNode(), "");
  p.release = "eager";
  EXPECT_EQ(p.validateForNode(), p.validate());
}

}  // namespace
}  // namespace mission_planner
