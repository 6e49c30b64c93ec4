#include "task_scheduler/grant_rule.h"

#include <stdexcept>

#include "task_scheduler/request_decision.h"
#include "task_scheduler/tpg_rule.h"

namespace task_scheduler
{
void GrantRule::installPlans(PlanGraph)
{
  throw std::logic_error("GrantRule: " + name() + " executes no plans");
}

SafetyRule::SafetyRule(std::unique_ptr<SafetyTest> test) : test_(std::move(test))
{
  if (!test_)
    throw std::invalid_argument("SafetyRule: no safety test");
}

Verdict SafetyRule::decide(FleetState& state, VehicleIndex v, double)
{
  return safetyVerdict(state, *test_, v);
}

std::unique_ptr<GrantRule> makeGrantRule(const std::string& name, const ResourceModel& model,
                                         const SchedulerParams& params)
{
  if (name == "tpg")
    return std::make_unique<TpgRule>(model, params.tpg_headway_s);
  return std::make_unique<SafetyRule>(makeSafetyTest(name));
}

}  // namespace task_scheduler
