#include <gtest/gtest.h>

#include <warehouse_params/config_check.h>

#include "mission_planner/planner_params.h"

namespace mission_planner
{
namespace
{
PlannerParams validParams()
{
  PlannerParams p;

  return p;
}

template <typename Change>
void expectRejected(Change change, const std::string& field)
{
  PlannerParams p = validParams();
  change(p);
  const std::string error = p.validate();
  EXPECT_EQ(error.rfind(field + ":", 0), 0u) << "expected an error naming " << field << ", got '" << error << "'";
}

TEST(PlannerParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  // The node's own two (PlannerNodeParams) beside the struct's.
  EXPECT_EQ(
    warehouse_params::configMismatches(MISSION_PLANNER_CONFIG, PlannerParams(), {"scenario_dir", "fleet_wait_s"}),
    std::vector<std::string>{});
}

TEST(PlannerParamsTest, DefaultsAreValid)
{
  EXPECT_EQ(validParams().validate(), "");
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

}  // namespace
}  // namespace mission_planner
