#include "task_scheduler/modified_banker_safety.h"

#include <algorithm>

namespace task_scheduler
{
bool ModifiedBankerSafety::isSafe(FleetState& state, VehicleIndex mover)
{
  if (completion_.run(state) == 0)
    return true;
  if (mover >= state.vehicleCount() || !state.candidate(mover))
    return false;
  std::size_t steps = 0;
  bool safe = false;
  while (!state.done(mover) && state.canStepAlone(mover))
  {
    state.step(mover);
    ++steps;
    if (completion_.run(state) == 0)
    {
      safe = true;
      break;
    }
  }
  for (; steps > 0; --steps)
    state.unstep(mover);
  return safe;
}

void ModifiedBankerSafety::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  const std::size_t unfinished = completion_.run(state, &finishable);
  if (unfinished == 0)
    return;
  auto count = [](const std::vector<char>& marks) { return std::count(marks.begin(), marks.end(), 1); };
  const std::vector<char> banker = finishable;
  auto best = count(finishable);
  for (VehicleIndex m = 0; m < state.vehicleCount(); ++m)
  {
    if (!state.candidate(m) || banker[m])
      continue;
    std::size_t steps = 0;
    while (!state.done(m) && state.canStepAlone(m))
    {
      state.step(m);
      ++steps;
      completion_.run(state, &trial_);
      if (state.done(m) || trial_[m])
      {
        trial_[m] = 1;
        const auto found = count(trial_);
        if (found > best)
        {
          best = found;
          finishable = trial_;
        }
        break;
      }
    }
    for (; steps > 0; --steps)
      state.unstep(m);
  }
}

}  // namespace task_scheduler
