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
  // This rule grants into states that only its search over interleavings shows safe. Judged after a fault by the
  // Modified Banker's test alone, such a state leaves vehicles blocked for good, though they could all finish
  // (S1 with agv_1's link cut from 100 to 160 s: stuck at t = 282 s). So the search has the last word.
  bool all = true;
  for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
    all = all && (!state.candidate(v) || finishable[v]);
  if (all)
    return;
  // The search starts with each vehicle in turn, as isSafe did with the one it granted.
  for (VehicleIndex first = 0; first < state.vehicleCount(); ++first)
  {
    if (!state.candidate(first))
      continue;
    seen_.clear();
    expansions_ = 0;
    if (search(state, first))
    {
      for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
        finishable[v] = finishable[v] || state.candidate(v);
      return;
    }
  }
}

}  // namespace task_scheduler
