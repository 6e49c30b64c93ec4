#include "task_scheduler/plan_graph.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace task_scheduler
{
namespace
{
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::uint32_t enterEvent(VisitId x)
{
  return 2 * x;
}
std::uint32_t exitEvent(VisitId x)
{
  return 2 * x + 1;
}

void appendNumber(std::string& out, std::uint32_t value)
{
  for (int shift = 0; shift < 32; shift += 8)
    out.push_back(static_cast<char>((value >> shift) & 0xffu));
}

}  // namespace

PlanGraph::PlanGraph(const ResourceModel& model, double headway_s)
  : model_(&model), headway_s_(headway_s), queues_(model.resources().size())
{
}

VisitId PlanGraph::allocate(VehicleIndex v, const Stage& stage, const VisitTiming& timing)
{
  VisitId x;
  if (!free_.empty())
  {
    x = free_.back();
    free_.pop_back();
  }
  else
  {
    x = static_cast<VisitId>(visits_.size());
    visits_.emplace_back();
    queue_pos_.push_back(0);
  }
  Visit& visit = visits_[x];
  visit = Visit();
  visit.vehicle = v;
  visit.stage = stage;
  visit.timing = timing;
  visit.used = true;
  return x;
}

void PlanGraph::release(VisitId x)
{
  const ResourceId r = visits_[x].stage.resource;
  std::vector<VisitId>& queue = queues_[r];
  const std::size_t at = position(x);
  queue.erase(queue.begin() + static_cast<std::ptrdiff_t>(at));
  reindex(r, at);
  visits_[x].used = false;
  free_.push_back(x);
}

void PlanGraph::appendToChain(VehicleIndex v, VisitId x)
{
  std::vector<VisitId>& chain = chains_[v];
  if (!chain.empty())
  {
    visits_[chain.back()].next = x;
    visits_[x].prev = chain.back();
  }
  chain.push_back(x);
}

void PlanGraph::addVehicle(ResourceId parking, double now)
{
  const auto v = static_cast<VehicleIndex>(chains_.size());
  chains_.emplace_back();
  retired_.push_back(0);
  const VisitId x = allocate(v, {parking, Direction::None}, {});
  visits_[x].entered = true;
  visits_[x].entered_at = now;
  appendToChain(v, x);
  queues_[parking].push_back(x);
  reindex(parking, queues_[parking].size() - 1);
}

void PlanGraph::reindex(ResourceId r, std::size_t from)
{
  const std::vector<VisitId>& queue = queues_[r];
  for (std::size_t k = from; k < queue.size(); ++k)
    queue_pos_[queue[k]] = static_cast<std::uint32_t>(k);
}

VisitId PlanGraph::nextOf(VehicleIndex v) const
{
  for (VisitId x : chains_[v])
    if (!visits_[x].entered)
      return x;
  return kNoVisit;
}

void PlanGraph::misplaced(VisitId x)
{
  // The order of visits is what keeps the fleet safe: never guess.
  throw std::logic_error("PlanGraph: visit " + std::to_string(x) + " is not where its queue index says");
}

void PlanGraph::dropPlanned(VehicleIndex v)
{
  std::vector<VisitId>& chain = chains_[v];
  while (!chain.empty() && !visits_[chain.back()].entered)
  {
    release(chain.back());
    chain.pop_back();
  }
  if (!chain.empty())
    visits_[chain.back()].next = kNoVisit;
}

void PlanGraph::retire(VehicleIndex v)
{
  dropPlanned(v);
  retired_.at(v) = 1;
}

bool PlanGraph::commit(VehicleIndex v, const std::vector<PlannedStage>& stages, const Prediction& predicted,
                       bool fallback)
{
  // The graph was acyclic: a cycle now must run through one of v's new visits.
  if (!fallback && nextOf(v) == kNoVisit)
  {
    // A joint re-plan's commit (v's plan dropped before): undone without a copy of the graph, which was a tenth of
    // a 500-vehicle run.
    const std::size_t visits_before = visits_.size();
    place(v, stages, &predicted);
    if (!cycleThrough(plannedOf(v)))
      return true;
    undoCommit(v, visits_before);
    return false;
  }
  const PlanGraph saved = *this;
  place(v, stages, &predicted);
  if (!cycleThrough(plannedOf(v)) && (!fallback || parkedCheck().empty()))
    return true;
  *this = saved;
  if (!fallback)
    return false;
  place(v, stages, nullptr);
  if (!cycleThrough(plannedOf(v)) && parkedCheck().empty())
    return true;
  *this = saved;
  return false;
}

void PlanGraph::undoCommit(VehicleIndex v, std::size_t visits_before)
{
  // dropPlanned releases the chain from its end: the visits taken from the back of the free list go back onto it
  // in the order they were taken from it. Those that were new are dropped from the free list and the table again.
  dropPlanned(v);
  free_.erase(std::remove_if(free_.begin(), free_.end(), [&](VisitId x) { return x >= visits_before; }), free_.end());
  visits_.resize(visits_before);
  queue_pos_.resize(visits_before);
}

std::vector<VisitId> PlanGraph::plannedOf(VehicleIndex v) const
{
  std::vector<VisitId> out;
  for (VisitId x : chains_[v])
    if (!visits_[x].entered)
      out.push_back(x);
  return out;
}

bool PlanGraph::commitLast(VehicleIndex v, const std::vector<Stage>& stages)
{
  std::vector<PlannedStage> planned;
  planned.reserve(stages.size());
  for (const Stage& stage : stages)
    planned.push_back({stage, {}, 0.0, false, kNoVisit});
  const PlanGraph saved = *this;
  place(v, planned, nullptr);
  if (!cycleThrough(plannedOf(v)) && parkedCheck().empty())
    return true;
  *this = saved;
  return false;
}

void PlanGraph::place(VehicleIndex v, const std::vector<PlannedStage>& stages, const Prediction* predicted)
{
  if (v >= chains_.size())
    throw std::invalid_argument("PlanGraph::commit: unknown vehicle " + std::to_string(v));
  // Where the planned visits of others stand in time, as the planner saw them.
  std::vector<double> planned_enter;
  if (predicted != nullptr)
    planned_enter = predicted->enter;
  dropPlanned(v);
  for (const PlannedStage& planned : stages)
  {
    const VisitId x = allocate(v, planned.stage, planned.timing);
    appendToChain(v, x);
    std::vector<VisitId>& queue = queues_[planned.stage.resource];
    auto at = queue.end();
    if (predicted != nullptr)
    {
      if (planned_enter.size() < visits_.size())
        planned_enter.resize(visits_.size(), kInfinity);
      planned_enter[x] = planned.enter;
      // After everything entered: where the planner placed it, or before the first planned one meant to enter
      // later.
      auto from = queue.begin();
      if (planned.placed && planned.after != kNoVisit)
      {
        from = std::find(queue.begin(), queue.end(), planned.after);
        from = from == queue.end() ? queue.begin() : from + 1;
      }
      // A resource the route comes back to: behind its own earlier visit.
      for (auto it = from; it != queue.end(); ++it)
        if (visits_[*it].vehicle == v)
          from = it + 1;
      at = std::find_if(from, queue.end(),
                        [&](VisitId other) {
                          return !visits_[other].entered && (planned.placed || planned_enter[other] > planned.enter);
                        });
    }
    const std::size_t index = static_cast<std::size_t>(at - queue.begin());
    queue.insert(at, x);
    reindex(planned.stage.resource, index);
  }
}

Verdict PlanGraph::orderCheck(VehicleIndex v) const
{
  const VisitId y = nextOf(v);
  if (y == kNoVisit)
    return Verdict::RouteDone;
  const Stage& stage = visits_[y].stage;
  const bool arc = model_->isArc(stage.resource);
  for (VisitId a : queues_[stage.resource])
  {
    if (a == y)
      return Verdict::Granted;
    if (!arc || visits_[a].stage.direction != stage.direction || !visits_[a].entered)
      return Verdict::OutOfOrder;
  }
  throw std::logic_error("PlanGraph: a planned visit is missing from its queue");
}

bool PlanGraph::promote(VehicleIndex v, double now)
{
  const VisitId y = nextOf(v);
  if (y == kNoVisit)
    return false;
  // Until when v, entering y now, holds it at the earliest: it passes (dwell), then clears it for the next one.
  const double gone = now + visits_[y].timing.dwell + visits_[y].timing.clear + headway_s_;
  // The vehicles ahead of y that are not about to come.
  const std::vector<VisitId>& queue = queues_[visits_[y].stage.resource];
  std::vector<VehicleIndex> passed;
  for (std::size_t k = position(y); k-- > 0;)
  {
    const Visit& before = visits_[queue[k]];
    if (before.entered || before.vehicle == v)
      break;
    if (nextOf(before.vehicle) == queue[k])
    {
      // It comes next from the stage it holds, entered at a known time: it asks at the earliest when that stage's
      // dwell is over.
      if (before.prev == kNoVisit || !visits_[before.prev].entered ||
          !(visits_[before.prev].entered_at + visits_[before.prev].timing.dwell > gone))
        break;
    }
    if (std::find(passed.begin(), passed.end(), before.vehicle) == passed.end())
      passed.push_back(before.vehicle);
  }
  if (passed.empty())
    return false;
  // v goes before them from here on: on every resource, each of v's planned visits moves ahead of theirs. The
  // order between v and them changes as a whole, so that their later visits do not wait on v's nor v's on theirs
  // the other way round; the result must stay acyclic.
  struct Move
  {
    VisitId visit;
    std::size_t from, to;
  };
  std::vector<Move> moves;
  std::vector<VisitId> moved;
  for (VisitId x : chains_[v])
  {
    if (visits_[x].entered)
      continue;
    std::vector<VisitId>& q = queues_[visits_[x].stage.resource];
    const std::size_t at = position(x);
    std::size_t to = at;
    while (to > 0 && !visits_[q[to - 1]].entered &&
           std::find(passed.begin(), passed.end(), visits_[q[to - 1]].vehicle) != passed.end())
      --to;
    if (to == at)
      continue;
    q.erase(q.begin() + static_cast<std::ptrdiff_t>(at));
    q.insert(q.begin() + static_cast<std::ptrdiff_t>(to), x);
    reindex(visits_[x].stage.resource, to);
    moves.push_back({x, at, to});
    moved.push_back(x);
  }
  // The graph was acyclic and nobody's last visit moves: a cycle now must run through a moved visit.
  if (!cycleThrough(moved))
    return true;
  for (auto it = moves.rbegin(); it != moves.rend(); ++it)
  {
    std::vector<VisitId>& q = queues_[visits_[it->visit].stage.resource];
    q.erase(q.begin() + static_cast<std::ptrdiff_t>(it->to));
    q.insert(q.begin() + static_cast<std::ptrdiff_t>(it->from), it->visit);
    reindex(visits_[it->visit].stage.resource, std::min(it->from, it->to));
  }
  return false;
}

bool PlanGraph::reaches(const std::vector<VisitId>& from, VisitId target) const
{
  std::vector<char> seen(2 * visits_.size(), 0);
  std::vector<std::uint32_t> todo;
  for (VisitId x : from)
    for (std::uint32_t e : {enterEvent(x), exitEvent(x)})
      if (pending(e) && !seen[e])
      {
        seen[e] = 1;
        todo.push_back(e);
      }
  while (!todo.empty())
  {
    const std::uint32_t e = todo.back();
    todo.pop_back();
    if (e / 2 == target)
      return true;
    forEachSuccessor(e,
                     [&](std::uint32_t s, double)
                     {
                       if (!seen[s] && pending(s))
                       {
                         seen[s] = 1;
                         todo.push_back(s);
                       }
                     });
  }
  return false;
}

void PlanGraph::entered(VehicleIndex v, double now)
{
  const VisitId y = nextOf(v);
  if (y == kNoVisit)
    throw std::logic_error("PlanGraph::entered: vehicle " + std::to_string(v) + " has no visit to enter");
  visits_[y].entered = true;
  visits_[y].entered_at = now;
}

void PlanGraph::left(VehicleIndex v)
{
  std::vector<VisitId>& chain = chains_[v];
  if (chain.size() < 2 || !visits_[chain[1]].entered)
    throw std::logic_error("PlanGraph::left: vehicle " + std::to_string(v) + " is not in transition");
  const VisitId x = chain.front();
  chain.erase(chain.begin());
  visits_[chain.front()].prev = kNoVisit;
  release(x);
}

template <typename F>
void PlanGraph::forEachSuccessor(std::uint32_t event, F&& f) const
{
  const VisitId x = event / 2;
  const Visit& visit = visits_[x];
  const ResourceId r = visit.stage.resource;
  const bool arc = model_->isArc(r);
  const std::vector<VisitId>& queue = queues_[r];
  const std::size_t at = position(x);
  const VisitId after = at + 1 < queue.size() ? queue[at + 1] : kNoVisit;
  const bool same = after != kNoVisit && visits_[after].stage.direction == visit.stage.direction;
  if (event % 2 == 0)
  {
    if (visit.next != kNoVisit)
      f(enterEvent(visit.next), visit.timing.dwell);
    if (visit.prev != kNoVisit)
      f(exitEvent(visit.prev), visits_[visit.prev].timing.clear);
    if (arc && same)
      f(enterEvent(after), headway_s_);
    return;
  }
  if (after == kNoVisit)
    return;
  if (!arc || !same)
  {
    f(enterEvent(after), 0.0);
    return;
  }
  // Behind x on the arc: it asks for its next stage only once x has left the arc.
  if (visits_[after].next != kNoVisit)
    f(enterEvent(visits_[after].next), headway_s_);
  // Room: the visit `capacity` places back, in the same run, enters after x has left.
  const std::uint32_t capacity = model_->resource(r).capacity;
  std::size_t k = at;
  for (std::uint32_t step = 0; step < capacity; ++step)
  {
    ++k;
    if (k >= queue.size() || visits_[queue[k]].stage.direction != visit.stage.direction)
      return;
  }
  f(enterEvent(queue[k]), 0.0);
}

std::vector<char> PlanGraph::waitingFor(VehicleIndex v) const
{
  std::vector<char> out(visits_.size(), 0);
  const std::vector<VisitId>& chain = chains_[v];
  VisitId held = kNoVisit;
  for (VisitId x : chain)
    if (visits_[x].entered)
      held = x;
  if (held == kNoVisit)
    return out;
  // Everything reachable from v's leaving its stage, not through v's own plan (which is being replaced).
  std::vector<char> seen(2 * visits_.size(), 0);
  std::vector<std::uint32_t> todo{exitEvent(held)};
  seen[exitEvent(held)] = 1;
  const auto own_plan = [&](std::uint32_t e)
  {
    const Visit& visit = visits_[e / 2];
    return visit.vehicle == v && !visit.entered;
  };
  while (!todo.empty())
  {
    const std::uint32_t e = todo.back();
    todo.pop_back();
    const auto follow = [&](std::uint32_t s, double)
    {
      if (seen[s] || own_plan(s))
        return;
      seen[s] = 1;
      if (s % 2 == 1)
        out[s / 2] = 1;
      todo.push_back(s);
    };
    forEachSuccessor(e, follow);  // from an exit: the resource's order only, not v's (replaced) chain
  }
  // An entry that waits means its exit waits too.
  for (std::uint32_t e = 0; e < seen.size(); e += 2)
    if (seen[e])
      out[e / 2] = 1;
  return out;
}

PlanGraph::Prediction PlanGraph::predict(double now, const std::vector<double>* leave_at) const
{
  Prediction out;
  const std::size_t events = 2 * visits_.size();
  out.enter.assign(visits_.size(), kInfinity);
  out.exit.assign(visits_.size(), kInfinity);
  std::vector<double> time(events, now);
  std::vector<std::uint32_t> indegree(events, 0);
  std::size_t pending_count = 0;
  for (std::uint32_t e = 0; e < events; ++e)
  {
    if (pending(e))
    {
      ++pending_count;
      forEachSuccessor(e, [&](std::uint32_t s, double) { ++indegree[s]; });
    }
  }
  std::vector<std::uint32_t> ready;
  // Events that happened are sources: entries at their times.
  for (VisitId x = 0; x < visits_.size(); ++x)
  {
    const Visit& visit = visits_[x];
    if (!visit.used || !visit.entered)
      continue;
    out.enter[x] = visit.entered_at;
    forEachSuccessor(enterEvent(x),
                     [&](std::uint32_t s, double delay)
                     {
                       if (pending(s))
                         time[s] = std::max(time[s], visit.entered_at + delay);
                     });
  }
  // Vehicles about to be re-planned leave their last stage when the caller says: those waiting for them follow.
  if (leave_at != nullptr)
    for (VehicleIndex v = 0; v < chains_.size() && v < leave_at->size(); ++v)
    {
      const VisitId last = chains_[v].back();
      if (!std::isfinite((*leave_at)[v]) || !visits_[last].entered)
        continue;
      const double at = std::max(now, (*leave_at)[v]);
      out.exit[last] = at;
      forEachSuccessor(exitEvent(last),
                       [&](std::uint32_t s, double delay)
                       {
                         if (pending(s))
                           time[s] = std::max(time[s], at + delay);
                       });
    }
  for (std::uint32_t e = 0; e < events; ++e)
    if (pending(e) && indegree[e] == 0)
      ready.push_back(e);
  std::size_t done = 0;
  while (!ready.empty())
  {
    const std::uint32_t e = ready.back();
    ready.pop_back();
    ++done;
    (e % 2 == 0 ? out.enter : out.exit)[e / 2] = time[e];
    forEachSuccessor(e,
                     [&](std::uint32_t s, double delay)
                     {
                       time[s] = std::max(time[s], time[e] + delay);
                       if (--indegree[s] == 0)
                         ready.push_back(s);
                     });
  }
  out.acyclic = done == pending_count;
  return out;
}

std::vector<std::uint32_t> PlanGraph::findCycle() const
{
  // Depth-first search over the pending events; a grey event met again closes a cycle.
  const std::size_t events = 2 * visits_.size();
  std::vector<char> colour(events, 0);  // 0 white, 1 grey (on the stack), 2 black
  std::vector<std::uint32_t> path;
  std::vector<std::vector<std::uint32_t>> pending_successors;
  for (std::uint32_t root = 0; root < events; ++root)
  {
    if (!pending(root) || colour[root] != 0)
      continue;
    path = {root};
    pending_successors.clear();
    pending_successors.emplace_back();
    forEachSuccessor(root, [&](std::uint32_t s, double) { pending_successors.back().push_back(s); });
    colour[root] = 1;
    while (!path.empty())
    {
      std::vector<std::uint32_t>& todo = pending_successors.back();
      if (todo.empty())
      {
        colour[path.back()] = 2;
        path.pop_back();
        pending_successors.pop_back();
        continue;
      }
      const std::uint32_t next = todo.back();
      todo.pop_back();
      if (colour[next] == 1)
      {
        const auto from = std::find(path.begin(), path.end(), next);
        return std::vector<std::uint32_t>(from, path.end());
      }
      if (colour[next] == 2 || !pending(next))
        continue;
      colour[next] = 1;
      path.push_back(next);
      pending_successors.emplace_back();
      forEachSuccessor(next, [&](std::uint32_t s, double) { pending_successors.back().push_back(s); });
    }
  }
  return {};
}

bool PlanGraph::cycleThrough(const std::vector<VisitId>& visits) const
{
  // Depth-first search from their events; a grey event met again closes a cycle. The successors still to try sit
  // on one flat stack, each open event's from begin.back() on (a vector per event was most of this search's time).
  std::vector<char> colour(2 * visits_.size(), 0);  // 0 white, 1 grey (on the path), 2 black
  std::vector<std::uint32_t> path, todo;
  std::vector<std::size_t> begin;
  const auto open = [&](std::uint32_t e)
  {
    colour[e] = 1;
    path.push_back(e);
    begin.push_back(todo.size());
    forEachSuccessor(e, [&](std::uint32_t s, double) { todo.push_back(s); });
  };
  for (VisitId x : visits)
    for (const std::uint32_t root : {enterEvent(x), exitEvent(x)})
    {
      if (!pending(root) || colour[root] != 0)
        continue;
      open(root);
      while (!path.empty())
      {
        if (todo.size() == begin.back())
        {
          colour[path.back()] = 2;
          path.pop_back();
          begin.pop_back();
          continue;
        }
        const std::uint32_t next = todo.back();
        todo.pop_back();
        if (colour[next] == 1)
          return true;
        if (colour[next] == 0 && pending(next))
          open(next);
      }
    }
  return false;
}

std::string PlanGraph::parkedCheck() const
{
  // Visits after x in its queue that belong to a vehicle still running: they would wait for ever.
  const auto follower = [&](VisitId x) -> VisitId
  {
    const std::vector<VisitId>& queue = queues_[visits_[x].stage.resource];
    for (auto it = std::find(queue.begin(), queue.end(), x); it != queue.end(); ++it)
      if (*it != x && !retired_[visits_[*it].vehicle])
        return *it;
    return kNoVisit;
  };
  for (VehicleIndex v = 0; v < chains_.size(); ++v)
  {
    if (chains_[v].empty())
      return "vehicle " + std::to_string(v) + " has no visit";
    const std::vector<VisitId> parked = retired_[v] ? chains_[v] : std::vector<VisitId>{chains_[v].back()};
    for (VisitId last : parked)
    {
      const VisitId after = follower(last);
      if (after != kNoVisit)
        return "vehicle " + std::to_string(visits_[after].vehicle) + " is ordered on " +
               model_->describe(visits_[last].stage.resource) + " after the last visit of vehicle " + std::to_string(v);
    }
  }
  return "";
}

std::string PlanGraph::check() const
{
  const std::string parked = parkedCheck();
  if (!parked.empty())
    return parked;
  if (!predict(0.0).acyclic)
    return "the plan graph has a cycle";
  return "";
}

std::string PlanGraph::key() const
{
  std::string out;
  for (const std::vector<VisitId>& chain : chains_)
  {
    appendNumber(out, static_cast<std::uint32_t>(chain.size()));
    for (VisitId x : chain)
    {
      appendNumber(out, visits_[x].stage.resource);
      out.push_back(static_cast<char>(static_cast<int>(visits_[x].stage.direction) + (visits_[x].entered ? 8 : 0)));
    }
  }
  // A visit is named by its vehicle and how many of the vehicle's visits follow it.
  for (const std::vector<VisitId>& queue : queues_)
  {
    appendNumber(out, static_cast<std::uint32_t>(queue.size()));
    for (VisitId x : queue)
    {
      appendNumber(out, visits_[x].vehicle);
      const std::vector<VisitId>& chain = chains_[visits_[x].vehicle];
      appendNumber(out, static_cast<std::uint32_t>(chain.end() - std::find(chain.begin(), chain.end(), x)));
    }
  }
  return out;
}

}  // namespace task_scheduler
