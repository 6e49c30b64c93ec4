// Vehicles that break down for good: retired where they stand, their missions given back, the fleet routed round.
#include <algorithm>
#include <utility>

#include "task_scheduler/task_scheduler.h"

namespace task_scheduler
{
using map_processing::GraphPath;
using map_processing::NodeId;

namespace
{
/// Calls node() for each lane node and arc() for each lane arc a resource covers.
template <typename Node, typename Arc>
void forParts(const Resource& resource, Node node, Arc arc)
{
  if (resource.kind == ResourceKind::Arc)
    arc(resource.arc);
  for (NodeId n : resource.nodes)
    node(n);
  for (map_processing::ArcId a : resource.arcs)
    arc(a);
}

}  // namespace

void TaskScheduler::othersOwn(const Vehicle& v, std::vector<char>& nodes, std::vector<char>& arcs) const
{
  const FleetState& state = supervisor_.state();
  const VehicleIndex self = supervisor_.index(v.id);
  nodes.assign(model_.graph().nodes().size(), 0);
  arcs.assign(model_.graph().arcs().size(), 0);
  for (ResourceId r = 0; r < model_.resources().size(); ++r)
  {
    const VehicleIndex owner = state.parkingOwner(r);
    if (owner != kNoVehicle && owner != self)
      forParts(
        model_.resource(r), [&](NodeId n) { nodes[n] = 1; }, [&](map_processing::ArcId a) { arcs[a] = 1; });
  }
}

bool TaskScheduler::crosses(const GraphPath& path, const std::vector<char>& nodes, const std::vector<char>& arcs)
{
  return std::any_of(path.nodes.begin(), path.nodes.end(), [&](NodeId n) { return nodes[n] != 0; }) ||
         std::any_of(path.arcs.begin(), path.arcs.end(), [&](map_processing::ArcId a) { return arcs[a] != 0; });
}

void TaskScheduler::blockedBy(const Vehicle& v, VehicleReport& report) const
{
  const VehicleIndex self = supervisor_.index(v.id);
  for (ResourceId r = 0; r < model_.resources().size(); ++r)
  {
    if (supervisor_.state().parkingOwner(r) == self)
      forParts(
        model_.resource(r), [&](NodeId n) { report.blocked_nodes.push_back(n); },
        [&](map_processing::ArcId a) { report.blocked_arcs.push_back(a); });
  }
}

bool TaskScheduler::checkSilence(double now)
{
  const std::size_t before = retired_;
  const auto seconds = [](double s) { return std::to_string(static_cast<long long>(s)) + " s"; };
  if (params_.breakdown_timeout_s > 0.0)
    for (auto& [id, v] : vehicles_)
      if (!v.retired && v.offline_since >= 0.0 && now - v.offline_since >= params_.breakdown_timeout_s)
        retire(id,
               "offline since t=" + seconds(v.offline_since) + ", longer than breakdown_timeout_s (" +
                 seconds(params_.breakdown_timeout_s) + ")",
               now);
  if (retired_ == 0)
    return retired_ > before;
  retireTrapped(now);  // those that have come to rest since
  if (params_.trapped_timeout_s <= 0.0)
    return retired_ > before;
  // With vehicles broken down the fleet can wedge where the network has no way round them (two vehicles facing
  // each other in what became a dead end). Once nobody has made progress for trapped_timeout_s, one vehicle with
  // work is taken as trapped, one at a time: the one that could not be routed round them, else the longest
  // without progress. Each retirement is for good, so this ends.
  double latest = -1.0;
  Vehicle* stuck = nullptr;
  for (auto& [id, v] : vehicles_)
  {
    if (v.retired || v.offline_since >= 0.0)
      continue;
    latest = std::max(latest, v.reported_at);
    if ((!v.mission && supervisor_.routeDone(id)) || !v.expected.empty() || v.lift_ref != 0)
      continue;
    if (stuck == nullptr || (v.want_route && !stuck->want_route) ||
        (v.want_route == stuck->want_route && v.reported_at < stuck->reported_at))
      stuck = &v;
  }
  // A retirement takes effect at once (routes round it, missions back): if nobody moves a few seconds after one,
  // the next goes.
  constexpr double kAfterRetirement = 10.0;
  if (stuck != nullptr && now - latest >= params_.trapped_timeout_s && now - retired_at_ >= kAfterRetirement)
    retire(stuck->id,
           "trapped: the fleet made no progress for " + seconds(now - latest) + " with vehicles broken down" +
             (stuck->want_route ? " and it found no route round them" : ""),
           now);
  return retired_ > before;
}

bool TaskScheduler::routeCrossesOthers(const Vehicle& v) const
{
  const FleetState& state = supervisor_.state();
  const VehicleIndex self = supervisor_.index(v.id);
  const std::vector<Stage>& route = state.route(self);
  for (std::size_t k = state.stageIndex(self) + 1; k < route.size(); ++k)
  {
    const VehicleIndex owner = state.parkingOwner(route[k].resource);
    if (owner != kNoVehicle && owner != self)
      return true;
  }
  return false;
}

std::string TaskScheduler::trappedReason(const Vehicle& v) const
{
  const FleetState& state = supervisor_.state();
  const VehicleIndex self = supervisor_.index(v.id);
  // Behind a broken-down vehicle on the same arc: it can never pass (it drives up to it and stops, within the arc).
  for (const Stage* stage :
       {&state.currentStage(self), state.inTransition(self) ? &state.trailingStage(self) : nullptr})
  {
    if (stage == nullptr || !model_.isArc(stage->resource))
      continue;
    for (VehicleIndex u : state.arcQueue(stage->resource))
    {
      if (u == self)
        break;
      if (state.retired(u))
        return "stuck behind " + supervisor_.id(u) + ", broken down on " + model_.describe(stage->resource);
    }
  }
  // Otherwise one still driving or lifting finishes that first (a healthy vehicle lowering a pallet delivers it).
  if (!v.expected.empty() || v.lift_ref != 0)
    return "";
  std::vector<char> nodes;
  std::vector<char> arcs;
  othersOwn(v, nodes, arcs);
  const NodeId from = supervisor_.position(v.id);
  if (nodes[from] != 0)
    return "its way on, node " + std::to_string(from) + ", is blocked by a broken-down vehicle";
  // Its route must end at its parking: its dock, or where it rests (which it may not be able to leave, but stays at).
  const NodeId parking =
    state.parking(self) == state.home(self) ? v.dock : model_.resource(state.parking(self)).nodes.front();
  if (model_.graph().shortestPathAvoiding(from, parking, nodes, arcs).empty())
    return "cut off from its parking (node " + std::to_string(parking) + ") by broken-down vehicles";
  return "";
}

void TaskScheduler::retire(const std::string& id, const std::string& reason, double now)
{
  Vehicle& v = vehicle(id);
  if (v.retired)
    return;
  v.retired = true;
  v.fault = reason;
  ++retired_;
  retired_at_ = now;
  v.expected.clear();
  v.lift_ref = 0;
  v.want_route = v.exit_pending = v.entering = v.just_freed = false;
  const std::string where =
    "on " + model_.describe(current(v).stage.resource) + " after node " + std::to_string(v.last_node);
  // Its route ends where it stands.
  v.stages = {current(v)};
  supervisor_.retire(id, now);
  v.base = supervisor_.state().stageIndex(supervisor_.index(id));
  std::optional<MissionOrder> mission = std::exchange(v.mission, std::nullopt);
  std::optional<MissionOrder> next = std::exchange(v.next_mission, std::nullopt);
  v.phase = VehiclePhase::Idle;
  replan_due_ = true;
  const std::string cause = id + " broke down " + where + ": " + reason;
  if (mission)
  {
    if (v.loaded)
      listener_.onStranded(id, mission->id, "its pallet is stranded on " + cause, now);
    else
      listener_.onMissionFailed(id, mission->id, cause, now);
  }
  if (next)
    listener_.onMissionFailed(id, next->id, cause, now);
  afterBreakdown(now);
  settle(now);
}

bool TaskScheduler::retireTrapped(double now)
{
  for (auto& [id, u] : vehicles_)
  {
    if (u.retired)
      continue;
    const std::string trapped = trappedReason(u);
    if (!trapped.empty())
    {
      retire(id, trapped, now);  // retires the ones trapped in turn, then does the rest
      return true;
    }
  }
  return false;
}

void TaskScheduler::afterBreakdown(double now)
{
  if (retireTrapped(now))
    return;
  const FleetState& state = supervisor_.state();
  std::vector<char> nodes;
  std::vector<char> arcs;
  for (auto& [id, u] : vehicles_)
  {
    if (u.retired)
      continue;
    othersOwn(u, nodes, arcs);
    const NodeId from = supervisor_.position(id);
    const auto cutOff = [&](NodeId to) -> std::string
    {
      if (!model_.graph().shortestPathAvoiding(from, to, nodes, arcs).empty())
        return "";
      return "node " + std::to_string(to) + " cannot be reached from node " + std::to_string(from) +
             " round broken-down vehicles";
    };
    // Work it can no longer reach goes back to the planner, which plans round the obstacles (or reports it).
    if (u.next_mission)
    {
      std::string why = cutOff(u.next_mission->input);
      if (why.empty())
        why = cutOff(u.next_mission->output);
      if (!why.empty())
        listener_.onMissionFailed(id, std::exchange(u.next_mission, std::nullopt)->id, why, now);
    }
    if (u.mission)
    {
      const bool loaded = u.phase == VehiclePhase::Carrying;
      const std::string why = u.phase == VehiclePhase::ToPick ? cutOff(u.mission->input)
                              : loaded                        ? cutOff(u.mission->output)
                                                              : std::string();
      if (!why.empty() && loaded)
      {
        // It cannot bring the pallet anywhere: it stays put with it, its mission is done again by others.
        retire(id, "carries a pallet for a truck that " + why, now);
        return;
      }
      if (!why.empty())
      {
        const int mission = std::exchange(u.mission, std::nullopt)->id;
        u.phase = VehiclePhase::Idle;
        listener_.onMissionFailed(id, mission, why, now);
        if (u.next_mission)
          listener_.onMissionFailed(id, std::exchange(u.next_mission, std::nullopt)->id, why, now);
      }
    }
    // A route through what broken-down vehicles hold is replaced by one round them.
    const VehicleIndex self = supervisor_.index(id);
    u.want_route = u.want_route || routeCrossesOthers(u);
    if (!u.mission && !state.done(self))
      u.want_route = true;
  }
}

}  // namespace task_scheduler
