#include "task_scheduler/modified_banker_safety.h"

#include <algorithm>

namespace task_scheduler
{
bool ModifiedBankerSafety::isSafe(FleetState& state, VehicleIndex mover)
{
  known_ = false;
  if (completion_.run(state) == 0)
    return true;
  if (mover >= state.vehicleCount() || !state.candidate(mover))
    return false;
  // Whatever else happens below, the answer is no for as long as the vehicles collected in obstacles_ stay put.
  completion_.unfinished(state, obstacles_);
  // The mover only ever gets in the others' way: if they cannot all finish even without it, no advance helps.
  if (completion_.run(state, nullptr, mover) != 0)
  {
    completion_.unfinished(state, obstacles_);
    known_ = true;
    return false;
  }

  // Quick accept: an advance to a stage no other candidate will need, past every static vehicle, lets the others
  // finish as if the mover were not there, and the mover last.
  const ResourceModel& model = state.model();
  const std::size_t resources = model.resources().size();
  if (++stamp_ == 0 || needed_.size() != resources)
  {
    for (auto* marks : {&needed_, &static_held_, &last_use_stamp_, &worst_stamp_})
      marks->assign(resources, 0);
    last_use_.assign(resources, 0);
    worst_.assign(resources, 0);
    worst_vehicle_.assign(resources, kNoVehicle);
    stamp_ = 1;
  }
  for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
  {
    if (v == mover || state.done(v))
      continue;
    if (!state.candidate(v))
    {
      static_held_[state.currentStage(v).resource] = stamp_;
      continue;
    }
    const auto& route = state.route(v);
    for (std::size_t j = state.stageIndex(v) + 1; j < route.size(); ++j)
      needed_[route[j].resource] = stamp_;
  }
  const auto& route = state.route(mover);
  std::size_t clear_from = state.stageIndex(mover) + 1;  // first stage index after the last static-held stage
  for (std::size_t j = route.size(); j > state.stageIndex(mover) + 1; --j)
    if (static_held_[route[j - 1].resource] == stamp_)
    {
      clear_from = j;
      break;
    }

  std::size_t steps = 0;
  bool safe = false;
  while (!state.done(mover) && state.canStepAlone(mover))
  {
    state.step(mover);
    ++steps;
    if (state.stageIndex(mover) >= clear_from && needed_[state.currentStage(mover).resource] != stamp_)
    {
      safe = true;
      break;
    }
  }
  for (; steps > 0; --steps)
    state.unstep(mover);
  if (safe)
    return true;

  // Otherwise the mover may need to finish before some of the others: the full test at every stage of the advance,
  // except where the mover would stand on a stage needed by a vehicle that stands on the mover's way on (or ahead
  // of it on that stage): neither could ever go first.
  const std::size_t here = state.stageIndex(mover);
  for (std::size_t j = here + 1; j < route.size(); ++j)
  {
    last_use_[route[j].resource] = j;
    last_use_stamp_[route[j].resource] = stamp_;
  }
  constexpr std::size_t kAhead = static_cast<std::size_t>(-1);
  for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
  {
    if (v == mover || !state.candidate(v))
      continue;
    const ResourceId at = state.currentStage(v).resource;
    const std::size_t reach = last_use_stamp_[at] == stamp_ ? last_use_[at] : 0;
    const auto& other = state.route(v);
    for (std::size_t j = state.stageIndex(v) + 1; j < other.size(); ++j)
    {
      const ResourceId r = other[j].resource;
      const std::size_t value = r == at ? kAhead : reach;
      if (worst_stamp_[r] != stamp_ || worst_[r] < value)
      {
        worst_[r] = value;
        worst_vehicle_[r] = v;
        worst_stamp_[r] = stamp_;
      }
    }
  }
  while (!state.done(mover) && state.canStepAlone(mover))
  {
    state.step(mover);
    ++steps;
    const ResourceId r = state.currentStage(mover).resource;
    if (worst_stamp_[r] == stamp_ && worst_[r] > state.stageIndex(mover))
    {
      obstacles_.push_back(worst_vehicle_[r]);
      continue;
    }
    if (completion_.run(state) == 0)
    {
      safe = true;
      break;
    }
    completion_.unfinished(state, residual_);
    obstacles_.insert(obstacles_.end(), residual_.begin(), residual_.end());
  }
  if (!safe)
    addAdvanceBlockers(state, mover);
  for (; steps > 0; --steps)
    state.unstep(mover);
  if (safe)
    return true;
  std::sort(obstacles_.begin(), obstacles_.end());
  obstacles_.erase(std::unique(obstacles_.begin(), obstacles_.end()), obstacles_.end());
  known_ = true;
  return false;
}

void ModifiedBankerSafety::addAdvanceBlockers(const FleetState& state, VehicleIndex mover)
{
  // Whoever stops the mover's advance where it stopped: the vehicles ahead of it on its arc, and those on its next
  // stage's resource.
  if (state.done(mover))
    return;
  const ResourceModel& model = state.model();
  const ResourceId here = state.currentStage(mover).resource;
  if (model.isArc(here))
    for (VehicleIndex v : state.holderQueue(here))
    {
      if (v == mover)
        break;
      obstacles_.push_back(v);
    }
  const ResourceId next = state.route(mover)[state.stageIndex(mover) + 1].resource;
  if (model.isArc(next))
  {
    const auto& queue = state.holderQueue(next);
    obstacles_.insert(obstacles_.end(), queue.begin(), queue.end());
  }
  else if (state.holders(next) > 0)
  {
    for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
      if (state.currentStage(v).resource == next)
        obstacles_.push_back(v);
  }
}

void ModifiedBankerSafety::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  const std::size_t unfinished = completion_.run(state, &finishable);
  if (unfinished == 0)
    return;
  auto count = [](const std::vector<char>& marks) { return std::count(marks.begin(), marks.end(), 1); };
  const auto all = count(finishable) + static_cast<std::ptrdiff_t>(unfinished);
  const std::vector<char> banker = finishable;
  auto best = count(finishable);
  // A vehicle the Banker's order finishes anyway frees all it holds then, more than advancing it first could;
  // so only the others are tried as the one that advances. Every stage of the advance is tried, since finishing
  // the pivot early need not finish everyone.
  for (VehicleIndex m = 0; m < state.vehicleCount() && best < all; ++m)
  {
    if (!state.candidate(m) || banker[m])
      continue;
    std::size_t steps = 0;
    while (!state.done(m) && state.canStepAlone(m) && best < all)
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
      }
    }
    for (; steps > 0; --steps)
      state.unstep(m);
  }
}

}  // namespace task_scheduler
