#include "task_scheduler/task_scheduler.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <utility>

namespace task_scheduler
{
namespace
{
using map_processing::GraphPath;
using map_processing::NodeId;

GraphPath concatenate(GraphPath a, const GraphPath& b)
{
  if (a.empty())
    return b;
  a.arcs.insert(a.arcs.end(), b.arcs.begin(), b.arcs.end());
  a.nodes.insert(a.nodes.end(), b.nodes.begin() + 1, b.nodes.end());
  a.length += b.length;
  return a;
}

}  // namespace

TaskScheduler::TaskScheduler(const map_processing::LaneGraph& graph, const SchedulerParams& params, VehicleLink& link,
                             SchedulerListener& listener, std::function<bool(int)> may_deliver)
  : spacing_(ArcSpacing::of(graph.footprint())),
    physical_(buildPhysicalModel(graph, spacing_)),
    model_(*physical_.model),
    holds_(*physical_.holds),
    motion_(model_, &holds_, graph.motion()),
    planner_(motion_, params.tpg_headway_s, params.tpg_slack_s),
    fleet_planner_(motion_, planner_, static_cast<std::size_t>(params.tpg_orders),
                   static_cast<std::size_t>(params.tpg_plans_max), 1),
    supervisor_(model_, params),
    params_(params),
    link_(link),
    listener_(listener),
    may_deliver_(std::move(may_deliver))
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(invalid);
  planner_.setTurnBack(physical_.turn_back);
}

TaskScheduler::Vehicle& TaskScheduler::vehicle(const std::string& id)
{
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end())
    throw std::invalid_argument("task_scheduler: unknown vehicle " + id);
  return it->second;
}

std::vector<std::string> TaskScheduler::vehicles() const
{
  std::vector<std::string> ids;
  for (const auto& [id, v] : vehicles_)
    ids.push_back(id);
  return ids;
}

std::vector<std::pair<std::string, MissionOrder>> TaskScheduler::heldMissions() const
{
  std::vector<std::pair<std::string, MissionOrder>> held;
  for (const auto& [id, v] : vehicles_)
    for (const std::optional<MissionOrder>& mission : {v.mission, v.next_mission})
      if (mission)
        held.emplace_back(id, *mission);
  return held;
}

std::string TaskScheduler::holderOf(int mission) const
{
  for (const auto& [id, order] : heldMissions())
    if (order.id == mission)
      return id;
  return {};
}

std::size_t TaskScheduler::stageOffset(const Vehicle& v) const
{
  return supervisor_.state().stageIndex(supervisor_.index(v.id)) - v.base;
}

void TaskScheduler::addVehicle(const std::string& id, NodeId dock, double now)
{
  supervisor_.addVehicle(id, dock, now);
  Vehicle v;
  v.id = id;
  v.dock = v.last_node = dock;
  GraphPath here;
  here.nodes = {dock};
  here.length = 0.0;
  v.stages = routeGeometry(model_, here);
  v.base = supervisor_.state().stageIndex(supervisor_.index(id));
  const map_processing::LaneGraph& graph = model_.graph();
  if (!graph.outArcs(dock).empty())  // facing along its first arc, as the simulators start it
    v.heading =
      headingOf(graph.node(dock).position, graph.node(graph.otherEnd(graph.outArcs(dock).front(), dock)).position);
  vehicles_.emplace(id, std::move(v));
}

void TaskScheduler::assign(const std::string& id, const MissionOrder& mission, double now)
{
  Vehicle& v = vehicle(id);
  if (v.retired)
  {
    listener_.onMissionFailed(id, mission.id, id + " has broken down: " + v.fault, now);
    return;
  }
  v.reported_at = std::max(v.reported_at, now);
  v.route_retry_at = 0.0;  // new work: planned now
  if (v.next_mission)
    throw std::logic_error("task_scheduler: " + id + " already has missions " + std::to_string(v.mission->id) +
                           " and " + std::to_string(v.next_mission->id));
  if (v.mission)
  {
    // Planned in time, the route runs on to the next station; otherwise it is routed at the truck.
    v.next_mission = mission;
    v.want_route = v.want_route || supervisor_.planGraph() != nullptr;
    drive(v, now);
    settle(now);
    return;
  }
  v.mission = mission;
  v.phase = VehiclePhase::ToPick;
  v.want_route = true;
  v.just_freed = false;
  drive(v, now);
  settle(now);
}

bool TaskScheduler::stationAction(const Vehicle& v, NodeId node) const
{
  if (!v.mission)
    return false;
  if (v.phase == VehiclePhase::ToPick)
    return node == v.mission->input;
  return v.phase == VehiclePhase::Carrying && node == v.mission->output && may_deliver_(v.mission->id);
}

template <typename Plan>
bool TaskScheduler::timedPlanning(Plan&& plan)
{
  if (planning_depth_ > 0)
    return plan();
  ++planning_depth_;
  const auto start = std::chrono::steady_clock::now();
  const bool planned = plan();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  --planning_depth_;
  planning_s_.push_back(took);
  planning_total_s_ += took;
  return planned;
}

bool TaskScheduler::tryRoute(Vehicle& v, double now)
{
  if (supervisor_.planGraph() != nullptr)
    return planRoute(v, now);
  const map_processing::LaneGraph& graph = model_.graph();
  const NodeId from = supervisor_.position(v.id);
  NodeId station = map_processing::kNoNode;
  if (v.phase == VehiclePhase::ToPick)
    station = v.mission->input;
  else if (v.phase == VehiclePhase::Carrying && may_deliver_(v.mission->id))
    station = v.mission->output;

  // Shortest first, then longer alternatives for the leg to the station (paper Section VI); with vehicles broken
  // down, those round them.
  std::vector<GraphPath> candidates;
  if (station == map_processing::kNoNode)
    candidates.push_back(graph.shortestPath(from, v.dock));
  else
  {
    const GraphPath home = graph.shortestPath(station, v.dock);
    for (const GraphPath& leg : graph.kShortestPaths(from, station, static_cast<std::size_t>(params_.k_routes)))
      if (!home.empty())
        candidates.push_back(concatenate(leg, home));
  }
  if (retired_ > 0)
  {
    std::vector<char> nodes;
    std::vector<char> arcs;
    othersOwn(v, nodes, arcs);
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const GraphPath& path) { return crosses(path, nodes, arcs); }),
                     candidates.end());
    const NodeId goal = station == map_processing::kNoNode ? v.dock : station;
    const GraphPath there = graph.shortestPathAvoiding(from, goal, nodes, arcs);
    const GraphPath home = goal == v.dock ? GraphPath() : graph.shortestPathAvoiding(goal, v.dock, nodes, arcs);
    if (!there.empty() && (goal == v.dock || !home.empty()))
      candidates.push_back(goal == v.dock ? there : concatenate(there, home));
  }
  const StageGeometry old = current(v);
  // Where turning in place would sweep a neighbour's footprint, the route must not leave by the arc the vehicle
  // comes by (it goes on and turns further on).
  const map_processing::ArcId came_by =
    v.at + 1 < old.nodes.size() ? arcBetween(old.nodes[old.nodes.size() - 2], old.nodes.back()) : v.arrived_by;
  const bool may_turn_back = physical_.mayTurnBack(from);
  for (const GraphPath& path : candidates)
  {
    if (path.empty() || (!may_turn_back && !path.arcs.empty() && path.arcs.front() == came_by))
      continue;
    const std::size_t offset = stageOffset(v);
    if (!supervisor_.setRoute(v.id, path, now))
    {
      keepRoute(v, offset);
      continue;
    }
    adoptRoute(v, routeGeometry(model_, path), old);
    return true;
  }
  return false;
}

bool TaskScheduler::planRequest(const Vehicle& v, const PlanGraph::Prediction& predicted, double now,
                                PlanRequest& request, bool move_on) const
{
  const VehicleIndex index = supervisor_.index(v.id);
  const FleetState& state = supervisor_.state();
  if (!state.online(index) || state.inTransition(index) || v.exit_pending || v.entering ||
      (state.done(index) && !v.mission && !move_on))
    return false;
  const Stage& held = state.currentStage(index);
  request.vehicle = index;
  request.start.node = supervisor_.position(v.id);
  request.start.heading = v.heading;
  request.start.ready = now;
  if (model_.isArc(held.resource))
  {
    // On its way along an arc: from the node it is heading for, when it is expected to ask for it.
    if (v.lift_ref != 0)
      return false;
    const map_processing::ArcId arc = model_.resource(held.resource).arc;
    request.start.arc = arc;
    request.start.heading = motion_.endHeading(arc, model_.graph().otherEnd(arc, request.start.node));
    const VisitId next = supervisor_.planGraph()->nextOf(index);
    if (next != kNoVisit && std::isfinite(predicted.enter[next]))
      request.start.ready = std::max(now, predicted.enter[next]);
  }
  else
  {
    // At the last node of its stage (inside a cluster, or driving to it, it keeps its plan for now).
    if (v.at + 1 < current(v).nodes.size() || !v.expected.empty())
      return false;
    request.start.came_by = v.arrived_by;
    if (v.lift_ref != 0)
      request.start.ready = now + motion_.params().liftS();
  }
  missionGoals(v, request);
  static const int ranks[] = {3, 2, 0, 1, 0};  // idle, to pick, picking, carrying, dropping: who frees work first
  request.rank = ranks[static_cast<int>(v.phase)];
  return true;
}

void TaskScheduler::missionGoals(const Vehicle& v, PlanRequest& request) const
{
  // The whole mission at once, so that the station's visit is planned with its way out: to the station, to
  // the truck if it may take the pallet, then the next mission if there is one, and on to the dock, where the
  // vehicle parks unless a next mission replaces that last leg first.
  const double lift = motion_.params().liftS();
  const auto work = [&](NodeId node)
  {
    request.goals.push_back({node, lift});
    request.work[node] = lift;
  };
  request.goals.clear();
  request.work.clear();
  if (v.mission && v.phase == VehiclePhase::ToPick)
    work(v.mission->input);
  const bool delivering = v.mission && (v.phase == VehiclePhase::ToPick || v.phase == VehiclePhase::Picking ||
                                        v.phase == VehiclePhase::Carrying);
  if (delivering && may_deliver_(v.mission->id))
    work(v.mission->output);
  if (v.next_mission && (v.phase == VehiclePhase::Dropping || (delivering && may_deliver_(v.mission->id))))
  {
    work(v.next_mission->input);
    work(v.next_mission->output);
  }
  request.goals.push_back({v.dock, 0.0});
}

NodeId TaskScheduler::restAt(const PlanRequest& request, const std::vector<int>& workers, int self) const
{
  // The last place of work, if it is an endpoint at a dead end with a resource of its own (staying there blocks
  // nobody's way, only its own spur), that no other request works at and the supervisor lets it rest at.
  if (!params_.tpg_rest_at_work || request.goals.size() < 2)
    return map_processing::kNoNode;
  const NodeId node = request.goals[request.goals.size() - 2].node;
  const ResourceId r = model_.nodeResource(node);
  return workers[r] == self && mayRestAtNode(request.vehicle, node) ? node : map_processing::kNoNode;
}

std::vector<int> TaskScheduler::workersOf(const std::vector<PlanRequest>& requests) const
{
  std::vector<int> workers(model_.resources().size(), -1);
  for (std::size_t i = 0; i < requests.size(); ++i)
    for (std::size_t k = 0; k + 1 < requests[i].goals.size(); ++k)
    {
      int& w = workers[model_.nodeResource(requests[i].goals[k].node)];
      w = w == -1 || w == static_cast<int>(i) ? static_cast<int>(i) : -2;
    }
  return workers;
}

std::vector<VehicleIndex> TaskScheduler::chooseRests(std::vector<PlanRequest>& requests) const
{
  const std::vector<int> workers = workersOf(requests);
  // Owners as the plans are to see them: the rests the re-planned vehicles had are given up, their new ones taken.
  std::vector<VehicleIndex> owners = parkingOwners(supervisor_.state());
  const FleetState& state = supervisor_.state();
  for (const PlanRequest& request : requests)
    if (state.parking(request.vehicle) != state.home(request.vehicle))
      owners[state.parking(request.vehicle)] = kNoVehicle;
  std::vector<char> taken(workers.size(), 0);
  for (std::size_t r = 0; r < workers.size(); ++r)
    taken[r] = workers[r] != -1 ? 1 : 0;
  for (std::size_t i = 0; i < requests.size(); ++i)
  {
    PlanRequest& request = requests[i];
    // After work, where the work ends; on its way to park (no work left), the nearest free place or its dock.
    const NodeId dock = request.goals.back().node;
    const NodeId rest = request.goals.size() > 1   ? restAt(request, workers, static_cast<int>(i))
                        : params_.tpg_rest_at_work ? nearestRest(request.vehicle, request.start.node, dock, taken)
                                                   : dock;
    if (rest == map_processing::kNoNode || rest == dock)
      continue;
    request.goals.back() = {rest, 0.0};
    owners[model_.nodeResource(rest)] = request.vehicle;
    taken[model_.nodeResource(rest)] = 1;
  }
  return owners;
}

bool TaskScheduler::mayRestAtNode(VehicleIndex v, NodeId node) const
{
  const ResourceId r = model_.nodeResource(node);
  return model_.graph().deadEndStation(node) && model_.resource(r).nodes.size() == 1 &&
         supervisor_.mayRest(v, {Stage{r, Direction::None}}) && supervisor_.state().mayRestAt(v, r);
}

NodeId TaskScheduler::nearestRest(VehicleIndex v, NodeId from, NodeId dock, const std::vector<char>& taken) const
{
  // The nearest endpoint it may rest at that is not taken, its dock if none is nearer: a long way home would cross
  // the others' work.
  const std::vector<double> metres = model_.graph().distancesFrom(from);
  NodeId best = dock;
  for (NodeId node = 0; node < metres.size(); ++node)
    if (node != from && metres[node] < metres[best] && !taken[model_.nodeResource(node)] && mayRestAtNode(v, node))
      best = node;
  return best;
}

bool TaskScheduler::moveOnResting(const std::vector<PlanRequest>& requests, double now)
{
  // A vehicle resting where a request must work (not its own) is moved on first, to another place to rest or home:
  // a leaf's way out crosses nobody's rest, so it can always be planned, if need be after every visit planned.
  const FleetState& state = supervisor_.state();
  const std::vector<int> workers = workersOf(requests);
  std::vector<char> needed(workers.size(), 0);
  for (std::size_t r = 0; r < workers.size(); ++r)
    needed[r] = workers[r] != -1 ? 1 : 0;
  bool moved = false;
  for (auto& [id, x] : vehicles_)
  {
    const VehicleIndex index = supervisor_.index(id);
    const ResourceId rest = state.parking(index);
    if (rest == state.home(index) || !needed[rest] || x.retired || x.mission || !state.done(index))
      continue;
    const PlanGraph& graph = *supervisor_.planGraph();
    const PlanGraph::Prediction predicted = graph.predict(now);
    PlanRequest request;
    if (!planRequest(x, predicted, now, request, true))
      continue;
    const NodeId to = params_.tpg_rest_at_work ? nearestRest(index, supervisor_.position(id), x.dock, needed) : x.dock;
    request.goals = {{to, 0.0}};
    const std::vector<char> avoid = ownedByOthers(parkingOwners(state), index);
    const std::optional<TimedRoute> timed = planner_.plan(graph, predicted, index, request.start, request.goals, avoid);
    const StageGeometry old = current(x);
    const std::size_t offset = stageOffset(x);
    bool committed = false;
    if (timed)
    {
      PlannedRoute route = fleet_planner_.route(request, *timed);
      committed = supervisor_.setRoute(id, route.path, now, &route.planned);
      if (committed)
        adoptRoute(x, std::move(route.stages), old);
      else
        keepRoute(x, offset);
    }
    if (!committed)
    {
      // Without a plan: after every visit planned.
      std::vector<char> nodes;
      std::vector<char> arcs;
      othersOwn(x, nodes, arcs);
      const GraphPath path = model_.graph().shortestPathAvoiding(supervisor_.position(id), to, nodes, arcs);
      committed = !path.empty() && supervisor_.setRoute(id, path, now);
      if (committed)
        adoptRoute(x, routeGeometry(model_, path), old);
      else
        keepRoute(x, offset);
    }
    if (committed)
    {
      x.just_freed = false;  // it goes now: another plan waits for its place
      drive(x, now);
      moved = true;
    }
  }
  return moved;
}

bool TaskScheduler::planRoute(Vehicle& v, double now)
{
  // Everyone that can be is re-planned with it; if no order plans them all, it alone, around the others. If that
  // fails too where the re-plan was large (more than tpg_retry_above vehicles), it tries again after tpg_retry_s
  // (or at the next pick, delivery, mission or vehicle coming or going): each try re-plans the others too, and a
  // search that finds nothing explores all it can reach; a few vehicles whose work cannot be fitted yet, trying at
  // every step, cost a 500-vehicle fleet more than everything else. A small fleet tries at every change: waiting
  // there took the 120 generated halls from 1.434 to 1.445 times lb_tight.
  if (now < v.route_retry_at)
    return false;
  if (timedPlanning([&] { return planRouteNow(v, now); }))
    return true;
  if (replan_large_)
    v.route_retry_at = now + params_.tpg_retry_s;
  return false;
}

bool TaskScheduler::planRouteNow(Vehicle& v, double now)
{
  if (replanAll(now) && !v.want_route)
    return true;
  const PlanGraph& graph = *supervisor_.planGraph();
  PlanRequest request;
  PlanGraph::Prediction predicted = graph.predict(now);
  if (!planRequest(v, predicted, now, request))
    return false;
  if (moveOnResting({request}, now))
  {
    predicted = graph.predict(now);  // the vehicles moved on have new plans
    if (!planRequest(v, predicted, now, request))
      return false;
  }
  std::vector<PlanRequest> alone{request};
  const std::vector<char> avoid = ownedByOthers(chooseRests(alone), request.vehicle);
  request = alone.front();
  const std::optional<TimedRoute> timed =
    planner_.plan(graph, predicted, request.vehicle, request.start, request.goals, avoid);
  if (!timed)
    return false;
  PlannedRoute route = fleet_planner_.route(request, *timed);
  const StageGeometry old = current(v);
  const std::size_t offset = stageOffset(v);
  if (!supervisor_.setRoute(v.id, route.path, now, &route.planned))
  {
    keepRoute(v, offset);
    return false;
  }
  adoptRoute(v, std::move(route.stages), old);
  return true;
}

bool TaskScheduler::replanAll(double now)
{
  const PlanGraph& graph = *supervisor_.planGraph();
  const PlanGraph::Prediction predicted = graph.predict(now);
  std::vector<PlanRequest> requests;
  const auto gather = [&](const PlanGraph::Prediction& predicted)
  {
    requests.clear();
    for (const auto& [id, v] : vehicles_)
    {
      PlanRequest request;
      if (planRequest(v, predicted, now, request))
        requests.push_back(std::move(request));
    }
  };
  gather(predicted);
  if (moveOnResting(requests, now))
    gather(graph.predict(now));
  replan_large_ = requests.size() > static_cast<std::size_t>(params_.tpg_retry_above);
  // A request that must work where a vehicle not re-planned now rests (or is to rest) waits for it to move on.
  std::vector<char> planned(supervisor_.state().vehicleCount(), 0);
  for (const PlanRequest& request : requests)
    planned[request.vehicle] = 1;
  requests.erase(std::remove_if(requests.begin(), requests.end(),
                                [&](const PlanRequest& request)
                                {
                                  for (const RouteGoal& goal : request.goals)
                                  {
                                    const VehicleIndex owner =
                                      supervisor_.state().parkingOwner(model_.nodeResource(goal.node));
                                    if (owner != kNoVehicle && owner != request.vehicle && !planned[owner])
                                      return true;
                                  }
                                  return false;
                                }),
                 requests.end());
  if (requests.empty())
    return false;
  const std::vector<VehicleIndex> owners = chooseRests(requests);
  std::optional<JointPlan> joint = fleet_planner_.plan(graph, requests, owners, now);
  if (!joint || joint->routes.empty())
    return false;
  // What each vehicle drives now, before the supervisor moves it onto the new routes.
  std::vector<std::pair<std::string, map_processing::GraphPath>> paths;
  std::vector<StageGeometry> held;
  for (const PlannedRoute& route : joint->routes)
  {
    paths.emplace_back(supervisor_.id(route.vehicle), route.path);
    held.push_back(current(vehicle(supervisor_.id(route.vehicle))));
  }
  supervisor_.replaceRoutes(paths, std::move(joint->graph), now);
  for (std::size_t k = 0; k < joint->routes.size(); ++k)
  {
    PlannedRoute& route = joint->routes[k];
    Vehicle& v = vehicle(paths[k].first);
    if (model_.isArc(held[k].stage.resource))
    {
      // It keeps the arc it is on in front of the new route.
      route.stages.insert(route.stages.begin(), held[k]);
      v.stages = std::move(route.stages);
      // The re-check inside replaceRoutes may already have granted it the node.
      v.base = supervisor_.state().stageIndex(route.vehicle) - (supervisor_.inTransition(v.id) ? 1 : 0);
      v.want_route = false;
    }
    else
      adoptRoute(v, std::move(route.stages), held[k]);
  }
  for (const PlannedRoute& route : joint->routes)
    drive(vehicle(supervisor_.id(route.vehicle)), now);
  return true;
}

void TaskScheduler::keepRoute(Vehicle& v, std::size_t offset)
{
  v.stages.erase(v.stages.begin(), v.stages.begin() + static_cast<std::ptrdiff_t>(offset));
  v.base = supervisor_.state().stageIndex(supervisor_.index(v.id));
}

void TaskScheduler::adoptRoute(Vehicle& v, std::vector<StageGeometry> stages, const StageGeometry& old)
{
  // The vehicle may be inside a cluster stage, short of the node the new route starts from: keep
  // the rest of the old stage in front of the new one.
  StageGeometry first = stages.front();
  if (v.at + 1 < old.nodes.size())
  {
    StageGeometry merged = old;
    merged.nodes.erase(merged.nodes.begin(), merged.nodes.begin() + static_cast<std::ptrdiff_t>(v.at));
    merged.points = slice(old.points, old.node_s[v.at], old.length);
    const double shift = old.node_s[v.at];
    merged.node_s.clear();
    for (std::size_t k = v.at; k < old.node_s.size(); ++k)
      merged.node_s.push_back(old.node_s[k] - shift);
    merged.length = old.length - shift;
    for (std::size_t k = 1; k < first.nodes.size(); ++k)
    {
      merged.nodes.push_back(first.nodes[k]);
      merged.node_s.push_back(merged.length + first.node_s[k]);
    }
    merged.points.insert(merged.points.end(), first.points.begin() + 1, first.points.end());
    merged.length += first.length;
    merged.exit = first.exit;
    first = merged;
  }
  stages.front() = first;
  v.stages = std::move(stages);
  // The re-check inside setRoute may already have granted the new route's next stage.
  v.base = supervisor_.state().stageIndex(supervisor_.index(v.id)) - (supervisor_.inTransition(v.id) ? 1 : 0);
  v.at = 0;
  v.want_route = false;
}

bool TaskScheduler::routeLeadsTo(const Vehicle& v, NodeId node) const
{
  for (std::size_t k = stageOffset(v); k < v.stages.size(); ++k)
    if (std::count(v.stages[k].nodes.begin(), v.stages[k].nodes.end(), node) > 0)
      return true;
  return false;
}

std::uint64_t TaskScheduler::sendGoto(Vehicle& v, NodeId node, map_processing::Polyline path, bool stop,
                                      Arrival arrival)
{
  GotoCommand command;
  command.vehicle = v.id;
  command.node = node;
  command.path = std::move(path);
  command.stop = stop;
  for (std::size_t k = command.path.size(); k-- > 1;)
    if (map_processing::distance(command.path[k - 1], command.path[k]) > 1e-9)
    {
      v.heading = headingOf(command.path[k - 1], command.path[k]);
      break;
    }
  const std::uint64_t ref = link_.sendGoto(command);
  v.expected.push_back({ref, arrival, std::move(command)});
  return ref;
}

void TaskScheduler::sendExit(Vehicle& v)
{
  const StageGeometry& next = current(v);
  // Out of the node's zone (then the node is released), and on to its place in the arc's queue.
  const std::vector<VehicleIndex>& queue = supervisor_.state().arcQueue(next.stage.resource);
  const auto place = std::find(queue.begin(), queue.end(), supervisor_.index(v.id));
  v.slot = static_cast<std::size_t>(place - queue.begin());
  const map_processing::ArcId arc = model_.resource(next.stage.resource).arc;
  const double clear = holds_.clearPoint(arc, next.entry);
  v.arc_s = std::max(clear, holds_.holdPoint(arc, next.entry, v.slot));
  v.entering = false;
  sendGoto(v, next.exit, slice(next.points, 0.0, clear), false, Arrival::LeftNode);
  sendGoto(v, next.exit, slice(next.points, clear, v.arc_s), false, Arrival::AtHold);
}

void TaskScheduler::startTransition(Vehicle& v, double now)
{
  const std::size_t offset = stageOffset(v);  // the supervisor already moved it: this is the new stage
  const StageGeometry& next = v.stages.at(offset);
  if (next.stage.direction != Direction::None)
  {
    const StageGeometry& here = v.stages.at(offset - 1);
    if (v.at + 1 < here.nodes.size() || stationAction(v, here.nodes[v.at]) || v.lift_ref != 0 || !v.expected.empty())
    {
      v.exit_pending = true;
      drive(v, now);
    }
    else
      sendExit(v);
    return;
  }
  const StageGeometry& here = v.stages.at(offset - 1);
  if (here.stage.direction == Direction::None &&
      (v.at + 1 < here.nodes.size() || stationAction(v, here.nodes[v.at]) || v.lift_ref != 0 || !v.expected.empty()))
  {
    // Straight from a node stage into the next (an endpoint and its junction), once done here.
    v.exit_pending = true;
    drive(v, now);
    return;
  }
  sendEntry(v);
}

void TaskScheduler::sendEntry(Vehicle& v)
{
  // Into the next node (then the stage before is released); stop there if something happens there.
  const std::size_t offset = stageOffset(v);
  const StageGeometry& next = v.stages.at(offset);
  const StageGeometry& here = v.stages.at(offset - 1);
  const NodeId node = next.nodes.front();
  const bool stop = stationAction(v, node) || offset + 1 == v.stages.size() || next.nodes.size() > 1;
  map_processing::Polyline path;
  if (here.stage.direction != Direction::None)
  {
    path = slice(here.points, v.arc_s, here.length);
    v.arrived_by = model_.resource(here.stage.resource).arc;
  }
  else
  {
    // From its node along the rest of this stage, then the next one's up to its first node.
    path = slice(here.points, here.node_s[v.at], here.length);
    const map_processing::Polyline rest = slice(next.points, 0.0, next.node_s.front());
    path.insert(path.end(), rest.begin() + (path.empty() ? 0 : 1), rest.end());
    v.arrived_by = arcBetween(here.nodes[v.at], node);
  }
  v.entering = true;
  sendGoto(v, node, std::move(path), stop, Arrival::EnteredNode);
}

map_processing::ArcId TaskScheduler::arcBetween(NodeId a, NodeId b) const
{
  for (map_processing::ArcId arc : model_.graph().outArcs(a))
    if (model_.graph().otherEnd(arc, a) == b)
      return arc;
  return std::numeric_limits<map_processing::ArcId>::max();
}

void TaskScheduler::drive(Vehicle& v, double now)
{
  if (!v.expected.empty() || v.lift_ref != 0 || (supervisor_.inTransition(v.id) && !v.exit_pending) ||
      !supervisor_.state().online(supervisor_.index(v.id)))
    return;
  const StageGeometry& stage = v.exit_pending ? v.stages.at(stageOffset(v) - 1) : current(v);
  if (stage.stage.direction != Direction::None)
  {
    // At its hold point on an arc: ask for the next node.
    if (supervisor_.request(v.id, now) == Verdict::Granted)
      startTransition(v, now);
    return;
  }
  const NodeId node = stage.nodes[v.at];
  v.last_node = node;
  if (stationAction(v, node))
  {
    const bool up = v.phase == VehiclePhase::ToPick;
    v.phase = up ? VehiclePhase::Picking : VehiclePhase::Dropping;
    v.lift_ref = link_.sendLift(v.id, up);
    return;
  }
  if (v.at + 1 < stage.nodes.size())
  {
    // On through the cluster to its next lane node.
    const NodeId to = stage.nodes[v.at + 1];
    v.arrived_by = arcBetween(node, to);
    sendGoto(v, to, slice(stage.points, stage.node_s[v.at], stage.node_s[v.at + 1]),
             stationAction(v, to) || v.at + 2 == stage.nodes.size(), Arrival::AtNode);
    return;
  }
  if (v.exit_pending)
  {
    v.exit_pending = false;
    if (current(v).stage.direction != Direction::None)
      sendExit(v);
    else
      sendEntry(v);
    return;
  }
  if (v.want_route)
    tryRoute(v, now);
  else if (v.just_freed)
    return;
  if (supervisor_.routeDone(v.id))
  {
    if (!v.mission)
      v.phase = VehiclePhase::Idle;
    return;
  }
  if (supervisor_.request(v.id, now) == Verdict::Granted)
    startTransition(v, now);
}

void TaskScheduler::reslotQueues()
{
  // Vehicles waiting on an arc move up as the ones ahead leave it.
  for (auto& [id, v] : vehicles_)
  {
    if (v.entering || supervisor_.inTransition(id))
      continue;
    const StageGeometry& stage = current(v);
    if (stage.stage.direction == Direction::None)
      continue;
    const std::vector<VehicleIndex>& queue = supervisor_.state().arcQueue(stage.stage.resource);
    const std::size_t place =
      static_cast<std::size_t>(std::find(queue.begin(), queue.end(), supervisor_.index(id)) - queue.begin());
    if (place >= v.slot)
      continue;
    const double hold = holds_.holdPoint(model_.resource(stage.stage.resource).arc, stage.entry, place);
    if (hold > v.arc_s + 1e-9)
    {
      const double from = v.arc_s;
      v.arc_s = hold;
      sendGoto(v, stage.exit, slice(stage.points, from, hold), false, Arrival::AtHold);
    }
    v.slot = place;
  }
}

void TaskScheduler::retryRoutesNow()
{
  for (auto& [id, v] : vehicles_)
    v.route_retry_at = 0.0;
}

void TaskScheduler::settle(double now)
{
  // Planned in time, every pallet picked or delivered (and every mission taken up) is a moment to plan the
  // fleet anew: plans made before were made against predictions that have since gone stale.
  if (replan_due_ && supervisor_.planGraph() != nullptr)
  {
    replan_due_ = false;
    retryRoutesNow();  // a pick or delivery changes what can be fitted
    timedPlanning([&] { return replanAll(now); });
  }
  // Grants made by the supervisor's re-checks, and routes that could not be given before, until
  // nothing changes (bounded: each pass either grants, routes, or stops).
  for (std::size_t pass = 0; pass < 4 * vehicles_.size() + 4; ++pass)
  {
    bool changed = false;
    for (const std::string& id : supervisor_.takeGrants())
    {
      if (vehicle(id).retired)
        continue;
      startTransition(vehicle(id), now);
      changed = true;
    }
    for (auto& [id, v] : vehicles_)
    {
      // A pallet held back for the loading order may now go to its truck.
      if (v.phase == VehiclePhase::Carrying && v.mission && !v.want_route && may_deliver_(v.mission->id))
        v.want_route = !routeLeadsTo(v, v.mission->output);
      // Routes planned before a vehicle broke down (or kept by a pick since) go round it.
      if (retired_ > 0 && !v.retired && !v.want_route)
        v.want_route = routeCrossesOthers(v);
      if (v.want_route && v.expected.empty() && v.lift_ref == 0 && !supervisor_.inTransition(id) &&
          current(v).stage.direction == Direction::None && v.at + 1 >= current(v).nodes.size())
      {
        const bool routed = tryRoute(v, now);
        if (routed)
        {
          drive(v, now);
          changed = true;
        }
      }
    }
    reslotQueues();
    if (!changed)
      break;
  }
}

void TaskScheduler::onArrived(const std::string& id, std::uint64_t ref, double now)
{
  Vehicle& v = vehicle(id);
  const auto it = std::find_if(v.expected.begin(), v.expected.end(), [&](const Expected& e) { return e.ref == ref; });
  if (it == v.expected.end())
    return;  // a duplicate or stale report
  v.reported_at = now;
  // Commands complete in order: everything up to ref has been done.
  const std::vector<Expected> done(v.expected.begin(), it + 1);
  v.expected.erase(v.expected.begin(), it + 1);
  for (const Expected& e : done)
  {
    v.distance_m += map_processing::polylineLength(e.command.path);
    switch (e.arrival)
    {
      case Arrival::LeftNode:
        supervisor_.advance(id, now);
        break;
      case Arrival::AtHold:
        break;
      case Arrival::EnteredNode:
        supervisor_.advance(id, now);
        v.entering = false;
        v.at = 0;
        v.arc_s = 0.0;
        break;
      case Arrival::AtNode:
        ++v.at;
        break;
    }
  }
  drive(v, now);
  settle(now);
}

void TaskScheduler::onLifted(const std::string& id, std::uint64_t ref, bool ok, const std::string& reason, double now)
{
  Vehicle& v = vehicle(id);
  if (ref != v.lift_ref || !v.mission)
    return;
  v.reported_at = now;
  v.lift_ref = 0;
  replan_due_ = true;
  const int mission = v.mission->id;
  if (!ok && v.loaded)
  {
    // The pallet is still on board: giving the mission back would have it picked a second time at its station
    // (a planner that knows it picked refuses, and the pallet is lost). A vehicle that cannot put its pallet down
    // is broken: the pallet is reported stranded, with where and why, and made again.
    retire(id, "its pallet could not be put down: " + reason, now);
    return;
  }
  if (!ok)
  {
    // Nothing is lost: the mission goes back to the planner with the reason, the vehicle home; so does the
    // next one, planned from where this one would have ended.
    v.mission.reset();
    v.phase = VehiclePhase::Idle;
    v.want_route = true;
    listener_.onMissionFailed(id, mission, reason, now);
    if (v.next_mission)
    {
      const int next = v.next_mission->id;
      v.next_mission.reset();
      listener_.onMissionFailed(id, next, "the mission before it failed: " + reason, now);
    }
  }
  else if (v.phase == VehiclePhase::Picking)
  {
    v.loaded = true;
    v.phase = VehiclePhase::Carrying;
    // A planned mission already leads on to the truck; a route home does not.
    v.want_route = supervisor_.planGraph() == nullptr || !may_deliver_(mission) || !routeLeadsTo(v, v.mission->output);
    listener_.onPicked(id, mission, now);
  }
  else
  {
    v.loaded = false;
    v.mission.reset();
    v.phase = VehiclePhase::Idle;
    if (v.next_mission)
    {
      // On to the next mission; a route planned in time already leads there.
      v.mission = v.next_mission;
      v.next_mission.reset();
      v.phase = VehiclePhase::ToPick;
      v.want_route = supervisor_.planGraph() == nullptr || !routeLeadsTo(v, v.mission->input);
    }
    else
      v.just_freed = true;  // the planner may give it its next mission right here, at the truck
    listener_.onDelivered(id, mission, now);
  }
  drive(v, now);
  settle(now);
}

bool TaskScheduler::awaitsReport(const std::string& id, std::uint64_t ref, bool lift) const
{
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end() || ref == 0)
    return false;
  const Vehicle& v = it->second;
  if (lift)
    return ref == v.lift_ref && v.mission.has_value();
  return std::any_of(v.expected.begin(), v.expected.end(), [&](const Expected& e) { return e.ref == ref; });
}

void TaskScheduler::setOnline(const std::string& id, bool online, double now)
{
  Vehicle& v = vehicle(id);
  if (v.retired)
    return;
  v.offline_since = online ? -1.0 : (v.offline_since < 0.0 ? now : v.offline_since);
  supervisor_.setOnline(id, online, now);
  retryRoutesNow();  // a vehicle that comes or goes changes what can be planned
  if (online)
    drive(vehicle(id), now);
  settle(now);
}

void TaskScheduler::resendCommands(const std::string& id, double now)
{
  Vehicle& v = vehicle(id);
  // A vehicle joins a path at its point nearest to it, so a command it had half done finishes
  // where it should; a lift already in the wanted position is answered at once.
  for (Expected& e : v.expected)
    e.ref = link_.sendGoto(e.command);
  if (v.lift_ref != 0)
    v.lift_ref = link_.sendLift(v.id, v.phase == VehiclePhase::Picking);
  drive(v, now);
  settle(now);
}

void TaskScheduler::reconnect(const std::string& id, bool resumed, double now)
{
  if (!resumed)
    resendCommands(id, now);  // while still offline nothing new goes out with them
  setOnline(id, true, now);
}

void TaskScheduler::poke(double now)
{
  checkSilence(now);
  for (auto& [id, v] : vehicles_)
  {
    v.just_freed = false;
    drive(v, now);
  }
  settle(now);
}

std::vector<std::string> TaskScheduler::describe() const
{
  static const char* phases[] = {"idle", "to_pick", "picking", "carrying", "dropping"};
  std::vector<std::string> lines;
  for (const auto& [id, v] : vehicles_)
  {
    const VehicleIndex index = supervisor_.index(id);
    const Stage& stage = supervisor_.state().currentStage(index);
    std::string line =
      id + ": " + phases[static_cast<int>(v.phase)] + " mission=" + std::to_string(v.mission ? v.mission->id : -1) +
      " on " + model_.describe(stage.resource) + " stage " + std::to_string(supervisor_.state().stageIndex(index)) +
      "/" + std::to_string(supervisor_.state().route(index).size()) +
      (supervisor_.inTransition(id) ? " in-transition" : "") + " waiting=" + toString(supervisor_.waitReason(id)) +
      " commands=" + std::to_string(v.expected.size()) + (v.lift_ref ? " lifting" : "") +
      (v.want_route ? " wants-route" : "") + (v.just_freed ? " just-freed" : "");
    if (supervisor_.state().stageIndex(index) + 1 < supervisor_.state().route(index).size())
      line += " next=" +
              model_.describe(supervisor_.state().route(index)[supervisor_.state().stageIndex(index) + 1].resource);
    lines.push_back(line);
  }
  return lines;
}

std::vector<VehicleReport> TaskScheduler::reports(double now) const
{
  std::vector<VehicleReport> out;
  for (const auto& [id, v] : vehicles_)
  {
    VehicleReport report;
    report.id = id;
    report.phase = v.phase;
    report.metrics = supervisor_.metrics(id, now);
    report.activity = supervisor_.state().online(supervisor_.index(id))
                        ? (supervisor_.waitReason(id) != Verdict::Granted ? Activity::Waiting
                           : (supervisor_.routeDone(id) && !v.mission)    ? Activity::Idle
                                                                          : Activity::Moving)
                        : Activity::Offline;
    report.mission = v.mission ? v.mission->id : -1;
    report.next_mission = v.next_mission ? v.next_mission->id : -1;
    report.last_node = v.last_node;
    report.loaded = v.loaded;
    report.broken = v.retired;
    report.fault = v.fault;
    if (v.retired)
      blockedBy(v, report);
    report.distance_m = v.distance_m;
    // Granted: the stage it holds (and, in transition, the one it comes from); the rest is ahead.
    const std::size_t offset = stageOffset(v);
    for (std::size_t k = offset > 0 && supervisor_.inTransition(id) ? offset - 1 : offset; k < v.stages.size(); ++k)
    {
      const Resource& resource = model_.resource(v.stages[k].stage.resource);
      std::vector<map_processing::ArcId> arcs = resource.kind == ResourceKind::Arc
                                                  ? std::vector<map_processing::ArcId>{resource.arc}
                                                  : std::vector<map_processing::ArcId>{};
      for (map_processing::ArcId arc : arcs)
      {
        (k <= offset ? report.granted_arcs : report.route_arcs).push_back(arc);
        if (k <= offset)
          report.route_arcs.push_back(arc);
      }
    }
    out.push_back(report);
  }
  return out;
}

}  // namespace task_scheduler
