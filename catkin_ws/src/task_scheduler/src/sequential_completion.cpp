#include "task_scheduler/sequential_completion.h"

namespace task_scheduler
{
std::size_t SequentialCompletion::run(const FleetState& state, std::vector<char>* finished, VehicleIndex absent)
{
  const ResourceModel& model = state.model();
  const std::size_t n = state.vehicleCount();
  if (slot_.size() != model.resources().size())
    slot_.assign(model.resources().size(), -1);
  absent_ = absent;
  blocked_stages_.assign(n, 0);
  removed_.assign(n, 0);
  queue_position_.assign(n, 0);
  ready_.clear();

  // Only resources some unfinished vehicle stands on can block anyone: parkings of finished vehicles are on no
  // other route.
  std::size_t slots = 0;
  for (VehicleIndex v = 0; v < n; ++v)
  {
    if (state.done(v) || v == absent)
      continue;
    const ResourceId r = state.currentStage(v).resource;
    if (slot_[r] < 0)
    {
      slot_[r] = static_cast<std::int32_t>(slots);
      if (slot_resource_.size() <= slots)
      {
        slot_resource_.resize(slots + 1);
        live_holders_.resize(slots + 1);
        front_.resize(slots + 1);
        waiters_.resize(slots + 1);
      }
      slot_resource_[slots] = r;
      live_holders_[slots] = 0;
      front_[slots] = model.isArc(r) && !state.holderQueue(r).empty() && state.holderQueue(r).front() == absent ? 1 : 0;
      waiters_[slots].clear();
      ++slots;
    }
    ++live_holders_[static_cast<std::size_t>(slot_[r])];
  }

  std::size_t candidates = 0;
  for (VehicleIndex v = 0; v < n; ++v)
  {
    if (!state.candidate(v) || v == absent)
      continue;
    ++candidates;
    const auto& route = state.route(v);
    const ResourceId here = route[state.stageIndex(v)].resource;
    // The hot loop of every safety test: plain pointers, so that nothing is reloaded per stage.
    const Stage* stage = route.data() + state.stageIndex(v) + 1;
    const Stage* const end = route.data() + route.size();
    const std::int32_t* const slot = slot_.data();
    const std::uint32_t* const live = live_holders_.data();
    std::uint32_t blocked = 0;
    for (; stage != end; ++stage)
    {
      const ResourceId r = stage->resource;
      const std::int32_t s = slot[r];
      if (s < 0)
        continue;
      if (live[s] > (r == here ? 1u : 0u))
      {
        ++blocked;
        waiters_[static_cast<std::size_t>(s)].push_back(v);
      }
    }
    blocked_stages_[v] = blocked;
    if (model.isArc(here))
    {
      const auto& queue = state.holderQueue(here);
      while (queue[queue_position_[v]] != v)
        ++queue_position_[v];
    }
    if (blocked_stages_[v] == 0 &&
        (!model.isArc(here) || queue_position_[v] == front_[static_cast<std::size_t>(slot_[here])]))
      ready_.push_back(v);
  }

  std::size_t finished_count = 0;
  while (!ready_.empty())
  {
    const VehicleIndex u = ready_.back();
    ready_.pop_back();
    removed_[u] = 1;
    ++finished_count;
    const ResourceId r = state.currentStage(u).resource;
    const auto s = static_cast<std::size_t>(slot_[r]);
    --live_holders_[s];
    for (VehicleIndex w : waiters_[s])
    {
      if (removed_[w])
        continue;
      const std::uint32_t others = live_holders_[s] - (state.currentStage(w).resource == r ? 1u : 0u);
      if (others == 0 && --blocked_stages_[w] == 0)
      {
        const ResourceId wr = state.currentStage(w).resource;
        if (!model.isArc(wr) || queue_position_[w] == front_[static_cast<std::size_t>(slot_[wr])])
          ready_.push_back(w);
      }
    }
    if (model.isArc(r))
    {
      // Only the front finishes, so the one behind it is the new front.
      const auto& queue = state.holderQueue(r);
      std::uint32_t next = ++front_[s];
      if (next < queue.size() && queue[next] == absent)
        next = ++front_[s];
      if (next < queue.size())
      {
        const VehicleIndex x = queue[next];
        if (state.candidate(x) && !removed_[x] && blocked_stages_[x] == 0)
          ready_.push_back(x);
      }
    }
  }

  for (std::size_t i = 0; i < slots; ++i)
    slot_[slot_resource_[i]] = -1;
  if (finished)
  {
    finished->assign(n, 0);
    for (VehicleIndex v = 0; v < n; ++v)
      (*finished)[v] = removed_[v];
  }
  return candidates - finished_count;
}

void SequentialCompletion::unfinished(const FleetState& state, std::vector<VehicleIndex>& out) const
{
  out.clear();
  for (VehicleIndex v = 0; v < state.vehicleCount() && v < removed_.size(); ++v)
    if (state.candidate(v) && v != absent_ && !removed_[v])
      out.push_back(v);
}

}  // namespace task_scheduler
