#include "task_scheduler/safety_test.h"

#include <stdexcept>

#include "task_scheduler/banker_safety.h"
#include "task_scheduler/lookahead_safety.h"
#include "task_scheduler/modified_banker_safety.h"

namespace task_scheduler
{
std::unique_ptr<SafetyTest> makeSafetyTest(const std::string& name)
{
  if (name == "banker")
    return std::make_unique<BankerSafety>();
  if (name == "modified_banker")
    return std::make_unique<ModifiedBankerSafety>();
  if (name == "lookahead")
    return std::make_unique<LookaheadSafety>();
  throw std::invalid_argument("unknown supervisor safety test '" + name + "' (banker, modified_banker, lookahead)");
}

}  // namespace task_scheduler
