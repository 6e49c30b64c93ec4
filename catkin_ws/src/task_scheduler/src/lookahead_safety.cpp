#include "task_scheduler/lookahead_safety.h"

namespace task_scheduler
{
bool LookaheadSafety::isSafe(FleetState& state, VehicleIndex mover)
{
  if (modified_.isSafe(state, mover))
    return true;
  seen_.clear();
  expansions_ = 0;
  return search(state, mover);
}

bool LookaheadSafety::search(FleetState& state, VehicleIndex first)
{
  // The result depends on the state only (routes do not change during the search), so a state seen before
  // already failed; the key covers positions, flags and arc queues.
  if (!seen_.insert(state.key()).second || ++expansions_ > max_expansions_)
    return false;
  if (completion_.run(state) == 0)
    return true;
  const std::size_t n = state.vehicleCount();
  // The vehicle that moved last goes on first: most passing manoeuvres are one vehicle clearing the way.
  for (std::size_t i = 0; i < n; ++i)
  {
    const VehicleIndex v = static_cast<VehicleIndex>((first + i) % n);
    if (!state.candidate(v) || !state.canStepAlone(v))
      continue;
    state.step(v);
    const bool safe = search(state, v);
    state.unstep(v);
    if (safe)
      return true;
    if (expansions_ > max_expansions_)
      return false;
  }
  return false;
}

void LookaheadSafety::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  modified_.findFinishable(state, finishable);
}

}  // namespace task_scheduler
