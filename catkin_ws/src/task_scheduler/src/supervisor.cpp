#include "task_scheduler/supervisor.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "task_scheduler/invariants.h"

namespace task_scheduler
{
using map_processing::GraphPath;
using map_processing::NodeId;

Supervisor::Supervisor(const ResourceModel& model, const SchedulerParams& params)
  : Supervisor(model, makeGrantRule(params.supervisor, model, params))
{
}

Supervisor::Supervisor(const ResourceModel& model, std::unique_ptr<SafetyTest> test)
  : Supervisor(model, test ? std::make_unique<SafetyRule>(std::move(test)) : std::unique_ptr<GrantRule>())
{
}

Supervisor::Supervisor(const ResourceModel& model, std::unique_ptr<GrantRule> rule)
  : model_(&model), rule_(std::move(rule)), state_(model), now_(-std::numeric_limits<double>::infinity())
{
  if (!rule_)
    throw std::invalid_argument("Supervisor: no safety test");
}

void Supervisor::addVehicle(const std::string& id, NodeId parking, double now)
{
  tick(now);
  if (hasVehicle(id))
    throw std::invalid_argument("Supervisor::addVehicle: vehicle '" + id + "' exists");
  if (parking >= model_->graph().nodes().size())
    throw std::invalid_argument("Supervisor::addVehicle: unknown parking node " + std::to_string(parking));
  const ResourceId r = model_->nodeResource(parking);
  for (VehicleIndex v = 0; v < state_.vehicleCount(); ++v)
  {
    const auto& route = state_.route(v);
    if (std::any_of(route.begin() + static_cast<std::ptrdiff_t>(state_.stageIndex(v)), route.end(),
                    [r](const Stage& s) { return s.resource == r; }))
      throw std::invalid_argument("Supervisor::addVehicle: parking " + model_->describe(r) + " is on the route of '" +
                                  ids_[v] + "'");
  }
  const VehicleIndex v = state_.addVehicle(r);
  rule_->addVehicle(state_, v, now);
  ids_.push_back(id);
  index_.emplace(id, v);
  exits_.push_back({parking});
  clocks_.emplace_back(Activity::Idle, now);
  moved_at_.push_back(0);
}

VehicleIndex Supervisor::index(const std::string& id) const
{
  const auto it = index_.find(id);
  if (it == index_.end())
    throw std::invalid_argument("Supervisor: unknown vehicle '" + id + "'");
  return it->second;
}

NodeId Supervisor::position(const std::string& id) const
{
  const VehicleIndex v = index(id);
  return exits_[v][state_.stageIndex(v)];
}

bool Supervisor::setRoute(const std::string& id, const GraphPath& path, double now,
                          const std::vector<PlannedStage>* plan)
{
  tick(now);
  const VehicleIndex v = index(id);
  const StagedRoute staged = model_->stages(path);
  return applyRoute(v, staged, path.nodes.front(), now, plan);
}

bool Supervisor::setRoute(const std::string& id, const std::vector<NodeId>& nodes, double now)
{
  tick(now);
  const VehicleIndex v = index(id);
  const StagedRoute staged = model_->stages(nodes);
  return applyRoute(v, staged, nodes.front(), now, nullptr);
}

bool Supervisor::endsAtParking(VehicleIndex v, const std::vector<Stage>& stages) const
{
  return stages.back() == Stage{state_.parking(v), Direction::None};
}

bool Supervisor::mayRest(VehicleIndex v, const std::vector<Stage>& stages) const
{
  // Only plans keep order where a vehicle stays (nothing is ordered after a chain's last visit); the safety tests
  // are proven for parkings fixed at the start.
  const ResourceId end = stages.back().resource;
  if (rule_->planGraph() == nullptr || model_->isArc(end))
    return false;
  for (VehicleIndex u = 0; u < state_.vehicleCount(); ++u)
    if (u != v && state_.home(u) == end)
      return false;
  return true;
}

bool Supervisor::applyRoute(VehicleIndex v, const StagedRoute& staged, NodeId start, double now,
                            const std::vector<PlannedStage>* plan)
{
  const Stage current = state_.currentStage(v);
  std::vector<Stage> stages;
  std::vector<NodeId> exits;
  if (model_->isArc(current.resource))
  {
    if (start != model_->exitNode(current))
      throw std::invalid_argument("Supervisor::setRoute: '" + ids_[v] + "' is on " +
                                  model_->describe(current.resource) + "; its new route must start at node " +
                                  std::to_string(model_->exitNode(current)));
    stages.push_back(current);
    exits.push_back(start);
  }
  else if (model_->nodeResource(start) != current.resource)
  {
    throw std::invalid_argument("Supervisor::setRoute: '" + ids_[v] + "' is on " + model_->describe(current.resource) +
                                ", not at node " + std::to_string(start));
  }
  stages.insert(stages.end(), staged.stages.begin(), staged.stages.end());
  exits.insert(exits.end(), staged.exits.begin(), staged.exits.end());
  const ResourceId end = stages.back().resource;
  if (!endsAtParking(v, stages))
  {
    if (!mayRest(v, stages))
      throw std::invalid_argument("Supervisor::setRoute: the route of '" + ids_[v] + "' must end at its parking " +
                                  model_->describe(state_.parking(v)) + " or a place it may rest at");
    if (!state_.mayRestAt(v, end))
      return false;
  }
  for (const Stage& stage : stages)
  {
    const VehicleIndex owner = state_.parkingOwner(stage.resource);
    if (owner != kNoVehicle && owner != v)
      return false;
  }
  // An offline vehicle is a static obstacle others were judged against where it is and where it goes: changing its
  // route would void that. While vehicles stay blocked after a fault, idle vehicles get no new work, so that the
  // others drain away and the blocked ones can be shown to finish.
  if (!state_.online(v) || (draining() && state_.done(v)))
    return false;

  // A refused route leaves everything as it was, place in the old route included.
  const FleetState::RouteMark old_route = state_.routeMark(v);
  const bool was_blocked = state_.blocked(v);
  state_.setBlocked(v, false);
  state_.setRest(v, end);
  state_.replaceRoute(v, std::move(stages));
  if (!rule_->acceptRoute(state_, v, plan, now))
  {
    state_.restoreRoute(v, old_route);
    state_.setBlocked(v, was_blocked);
    return false;
  }
  exits_[v] = std::move(exits);
  invalidateWaits();
  if (state_.done(v))
    stopWaiting(v);
  settleActivity(v, now);
  refreshBlocked();
  recheck(now);
  return true;
}

void Supervisor::replaceRoutes(const std::vector<std::pair<std::string, GraphPath>>& routes, PlanGraph graph,
                               double now)
{
  tick(now);
  const std::string broken = graph.check();
  if (!broken.empty())
    throw std::logic_error("Supervisor::replaceRoutes: " + broken);
  // Every route is checked before any is installed: each starts where its vehicle is and ends at its parking or at
  // a new rest, free of everybody else (their new routes included) and chosen by no other.
  FleetState::ReplacedRoutes replaced;
  std::vector<std::vector<Stage>> all_stages(routes.size());
  std::vector<std::vector<NodeId>> all_exits(routes.size());
  for (std::size_t k = 0; k < routes.size(); ++k)
  {
    const auto& [id, path] = routes[k];
    const VehicleIndex v = index(id);
    const Stage current = state_.currentStage(v);
    const StagedRoute staged = model_->stages(path);
    std::vector<Stage>& stages = all_stages[k];
    std::vector<NodeId>& exits = all_exits[k];
    if (model_->isArc(current.resource))
    {
      stages.push_back(current);
      exits.push_back(model_->exitNode(current));
    }
    stages.insert(stages.end(), staged.stages.begin(), staged.stages.end());
    exits.insert(exits.end(), staged.exits.begin(), staged.exits.end());
    if (stages.front() != current || (!endsAtParking(v, stages) && !mayRest(v, stages)))
      throw std::invalid_argument("Supervisor::replaceRoutes: the route of '" + id +
                                  "' does not start where it is or end at its parking or a place it may rest at");
    replaced.emplace_back(v, &stages);
  }
  for (std::size_t k = 0; k < routes.size(); ++k)
  {
    const VehicleIndex v = replaced[k].first;
    const ResourceId end = all_stages[k].back().resource;
    bool taken = false;
    for (std::size_t j = 0; j < routes.size(); ++j)
      taken = taken || (j != k && all_stages[j].back().resource == end);
    if (end != state_.parking(v) && (taken || !state_.mayRestAt(v, end, &replaced)))
      throw std::invalid_argument("Supervisor::replaceRoutes: the route of '" + routes[k].first + "' ends at " +
                                  model_->describe(end) + ", which is not free to rest at");
  }
  for (std::size_t k = 0; k < routes.size(); ++k)
  {
    const VehicleIndex v = replaced[k].first;
    state_.setRest(v, all_stages[k].back().resource);
    state_.replaceRoute(v, std::move(all_stages[k]));
    exits_[v] = std::move(all_exits[k]);
    if (state_.done(v))
      stopWaiting(v);
    settleActivity(v, now);
  }
  rule_->installPlans(std::move(graph));
  invalidateWaits();
  recheck(now);
}

Verdict Supervisor::request(const std::string& id, double now)
{
  tick(now);
  const VehicleIndex v = index(id);
  if (state_.retired(v))
    return Verdict::Offline;
  if (state_.inTransition(v))
  {
    const auto it = std::find(granted_.begin(), granted_.end(), v);
    if (it == granted_.end())
      return Verdict::InTransition;
    granted_.erase(it);
    return Verdict::Granted;
  }
  const Verdict verdict = decide(v);
  if (verdict == Verdict::Granted)
  {
    stopWaiting(v);
    grant(v, now);
    if (rule_->grantsOpenResources())
      recheck(now, state_.currentStage(v).resource);
  }
  else if (isWait(verdict))
  {
    clocks_[v].countDenial();
    wait(v, verdict, now);
  }
  return verdict;
}

void Supervisor::advance(const std::string& id, double now)
{
  tick(now);
  const VehicleIndex v = index(id);
  if (!state_.inTransition(v) || state_.retired(v))
    throw std::logic_error("Supervisor::advance: '" + id + "' has no stage it is entering");
  const ResourceId released = state_.trailingStage(v).resource;
  state_.clearPrevious(v);
  rule_->left(state_, v);
  settleActivity(v, now);
  refreshBlocked();
  // The grant that began this transition changed who stands where, so safety denials are worth another look too.
  recheck(now, blocked_count_ > 0 ? kNoResource : released);
}

void Supervisor::setOnline(const std::string& id, bool online, double now)
{
  tick(now);
  const VehicleIndex v = index(id);
  if (state_.online(v) == online || state_.retired(v))
    return;
  state_.setOnline(v, online);
  if (online)
    --offline_count_;
  else
    ++offline_count_;
  if (!online)
    stopWaiting(v);
  invalidateWaits();
  settleActivity(v, now);
  degraded_ = true;  // recompute who is blocked even if nobody is offline any more
  refreshBlocked();
  recheck(now);
}

void Supervisor::retire(const std::string& id, double now)
{
  setOnline(id, false, now);
  const VehicleIndex v = index(id);
  if (state_.retired(v))
    return;
  exits_[v] = {exits_[v][state_.stageIndex(v)]};
  // A grant it was not yet told of is void: it never drives again (it stays in transition if it was).
  granted_.erase(std::remove(granted_.begin(), granted_.end(), v), granted_.end());
  state_.retire(v);
  rule_->retired(state_, v);
  invalidateWaits();
  settleActivity(v, now);
  degraded_ = true;
  refreshBlocked();
  recheck(now);
}

std::vector<std::string> Supervisor::takeGrants()
{
  std::vector<std::string> ids;
  ids.reserve(granted_.size());
  for (VehicleIndex v : granted_)
    ids.push_back(ids_[v]);
  granted_.clear();
  return ids;
}

std::vector<std::string> Supervisor::waiting() const
{
  std::vector<std::string> ids;
  ids.reserve(waiting_.size());
  for (const WaitEntry& entry : waiting_)
    ids.push_back(ids_[entry.vehicle]);
  return ids;
}

Verdict Supervisor::waitReason(const std::string& id) const
{
  const VehicleIndex v = index(id);
  for (const WaitEntry& entry : waiting_)
    if (entry.vehicle == v)
      return entry.reason;
  return Verdict::Granted;
}

VehicleMetrics Supervisor::metrics(const std::string& id, double now) const
{
  return clocks_[index(id)].read(now);
}

std::vector<std::string> Supervisor::invariantViolations() const
{
  return task_scheduler::invariantViolations(state_);
}

void Supervisor::tick(double now)
{
  if (now < now_)
    throw std::invalid_argument("Supervisor: time went back from " + std::to_string(now_) + " to " +
                                std::to_string(now));
  now_ = now;
}

Verdict Supervisor::decide(VehicleIndex v)
{
  const Verdict physical = state_.physicalCheck(v);
  if (physical != Verdict::Granted)
    return physical;
  if (state_.blocked(v))
    return Verdict::Blocked;
  return rule_->decide(state_, v, now_);
}

void Supervisor::grant(VehicleIndex v, double now)
{
  state_.enterNext(v);
  rule_->entered(state_, v, now);
  moved_at_[v] = ++moves_;
  clocks_[v].countGrant();
  clocks_[v].enter(Activity::Moving, now);
}

void Supervisor::wait(VehicleIndex v, Verdict reason, double now)
{
  const auto it =
    std::find_if(waiting_.begin(), waiting_.end(), [v](const WaitEntry& entry) { return entry.vehicle == v; });
  if (it == waiting_.end())
  {
    WaitEntry entry;
    entry.vehicle = v;
    waiting_.push_back(entry);
    note(waiting_.back(), reason);
  }
  else
  {
    note(*it, reason);
  }
  clocks_[v].enter(Activity::Waiting, now);
}

void Supervisor::stopWaiting(VehicleIndex v)
{
  waiting_.erase(
    std::remove_if(waiting_.begin(), waiting_.end(), [v](const WaitEntry& entry) { return entry.vehicle == v; }),
    waiting_.end());
}

void Supervisor::settleActivity(VehicleIndex v, double now)
{
  Activity activity = Activity::Moving;
  if (!state_.online(v))
    activity = Activity::Offline;
  else if (state_.done(v) && !state_.inTransition(v))
    activity = Activity::Idle;
  else if (std::any_of(waiting_.begin(), waiting_.end(), [v](const WaitEntry& entry) { return entry.vehicle == v; }))
    activity = Activity::Waiting;
  clocks_[v].enter(activity, now);
}

void Supervisor::refreshBlocked()
{
  if (offline_count_ == 0 && blocked_count_ == 0 && !degraded_)
    return;
  for (VehicleIndex v = 0; v < state_.vehicleCount(); ++v)
    state_.setBlocked(v, false);
  rule_->findFinishable(state_, finishable_);
  invalidateWaits();
  degraded_ = false;
  blocked_count_ = 0;
  for (VehicleIndex v = 0; v < state_.vehicleCount(); ++v)
    if (state_.candidate(v) && !finishable_[v])
    {
      state_.setBlocked(v, true);
      ++blocked_count_;
    }
}

ResourceId Supervisor::waitedOn(VehicleIndex v, Verdict reason) const
{
  switch (reason)
  {
    case Verdict::NotFront:
      return state_.currentStage(v).resource;
    case Verdict::Occupied:
    case Verdict::OppositeDirection:
    case Verdict::OutOfOrder:
      return state_.route(v)[state_.stageIndex(v) + 1].resource;
    default:
      return kNoResource;
  }
}

void Supervisor::note(WaitEntry& entry, Verdict verdict)
{
  entry.reason = verdict;
  entry.on = waitedOn(entry.vehicle, verdict);
  entry.checked = moves_;
  const std::vector<VehicleIndex>* obstacles = verdict == Verdict::Unsafe ? rule_->obstacles() : nullptr;
  entry.obstacles_known = obstacles != nullptr;
  if (obstacles)
    entry.obstacles = *obstacles;
}

bool Supervisor::mayHaveChanged(const WaitEntry& entry, ResourceId released) const
{
  if (entry.on != kNoResource)
    return released == kNoResource || entry.on == released;
  if (!entry.obstacles_known)
    return true;
  return std::any_of(entry.obstacles.begin(), entry.obstacles.end(),
                     [&](VehicleIndex o) { return moved_at_[o] > entry.checked; });
}

void Supervisor::invalidateWaits()
{
  for (WaitEntry& entry : waiting_)
    entry.obstacles_known = false;
}

void Supervisor::recheck(double now, ResourceId released)
{
  // Under a safety test one pass suffices: a grant made here frees nothing physically, and its advance() re-checks
  // again. Room, direction and order only change when a vehicle leaves a resource, so such waits are re-checked
  // only then. Under a plan order a grant can also open a resource to the vehicle ordered next (it follows on the
  // same arc): those are re-checked in further passes.
  std::vector<ResourceId> opened{released};
  while (!opened.empty())
  {
    const ResourceId resource = opened.back();
    opened.pop_back();
    for (std::size_t i = 0; i < waiting_.size();)
    {
      const VehicleIndex v = waiting_[i].vehicle;
      if (!mayHaveChanged(waiting_[i], resource))
      {
        ++i;
        continue;
      }
      const Verdict verdict = decide(v);
      if (verdict == Verdict::Granted)
      {
        waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(i));
        grant(v, now);
        granted_.push_back(v);
        if (rule_->grantsOpenResources())
          opened.push_back(state_.currentStage(v).resource);
        continue;
      }
      if (!isWait(verdict))
      {
        waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      note(waiting_[i], verdict);
      ++i;
    }
  }
}

}  // namespace task_scheduler
