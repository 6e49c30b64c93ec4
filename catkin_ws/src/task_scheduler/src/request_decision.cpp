#include "task_scheduler/request_decision.h"

namespace task_scheduler
{
Verdict decideRequest(FleetState& state, SafetyTest* test, VehicleIndex v)
{
  const Verdict physical = state.physicalCheck(v);
  if (physical != Verdict::Granted || test == nullptr)
    return physical;
  if (state.blocked(v))
    return Verdict::Blocked;
  return safetyVerdict(state, *test, v);
}

Verdict safetyVerdict(FleetState& state, SafetyTest& test, VehicleIndex v)
{
  // The transition completes without needing anything new, so the state to judge is the one after it.
  state.step(v);
  const bool safe = test.isSafe(state, v);
  state.unstep(v);
  return safe ? Verdict::Granted : Verdict::Unsafe;
}

}  // namespace task_scheduler
