#include "mission_planner/mission_planner.h"

#include <map_processing/spur.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mission_planner
{
MissionPlanner::MissionPlanner(const map_processing::LaneGraph& graph, MissionPlan plan, const PlannerParams& params)
  : full_graph_(graph),
    graph_(&graph),
    paths_(std::make_unique<map_processing::PathCache>(graph)),
    dispatch_busy_(params.dispatch_busy),
    max_pallets_per_order_(params.max_pallets_per_order),
    book_(std::move(plan), parseReleasePolicy(params.release)),
    strategy_(makeStrategy(params))
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(invalid);
  if (params.cost == "time")
  {
    // A station serves one pallet per production interval; one in a dead end also one vehicle at a time.
    // How the vehicles move is the lane graph's (map_processing's parameters, or the simulated world's in a batch).
    const map_processing::VehicleMotion& motion = graph.motion();
    time_.emplace();
    time_->speed = motion.speed;
    time_->lift_s = motion.liftS();
    for (map_processing::NodeId s : graph.stations(map_processing::NodeKind::Loading))
    {
      double service = motion.liftS() + params.production_delay_s;
      if (const std::optional<map_processing::Spur> spur = map_processing::spurAt(graph, s))
        service = std::max(service, 2.0 * spur->length / motion.speed + motion.liftS() + M_PI / motion.yaw_rate);
      time_->service_s[s] = service;
    }
  }
}

TruckOrder MissionPlanner::checkOrder(const std::string& xml, const std::string& source) const
{
  TruckOrder order = parseTruckOrder(xml, source, max_pallets_per_order_);
  validateAgainstMap({order}, full_graph_);  // the whole map: a station blocked now may open again
  return order;
}

TimeCosts MissionPlanner::timeCosts() const
{
  TimeCosts costs = *time_;
  for (const auto& [mission, input] : input_of_)
    if (book_.state(mission) == MissionState::Assigned)
      costs.busy_s[input] += costs.service_s[input];
  return costs;
}

double MissionPlanner::stillToDrive(const std::string& vehicle, map_processing::NodeId at)
{
  const auto mission = mission_of_.find(vehicle);
  const auto end = ends_at_.find(vehicle);
  if (at == map_processing::kNoNode || mission == mission_of_.end() || end == ends_at_.end())
    return 0.0;
  const bool picked = book_.state(mission->second) != MissionState::Assigned;
  const auto found = input_of_.find(mission->second);
  const map_processing::NodeId input = found == input_of_.end() ? map_processing::kNoNode : found->second;
  StillToDrive& known = still_to_drive_[vehicle];
  if (known.at == at && known.mission == mission->second && known.input == input && known.picked == picked)
    return known.metres;
  double metres = 0.0;
  map_processing::NodeId from = at;
  if (!picked && input != map_processing::kNoNode)
  {
    metres += paths_->shortestPath(from, input).length;
    from = input;
  }
  metres += paths_->shortestPath(from, end->second).length;
  known = {at, mission->second, input, picked, std::isfinite(metres) ? metres : 0.0};
  return known.metres;
}

void MissionPlanner::removeVehicle(const std::string& name)
{
  vehicles_.erase(
    std::remove_if(vehicles_.begin(), vehicles_.end(), [&](const VehicleStatus& v) { return v.name == name; }),
    vehicles_.end());
  mission_of_.erase(name);
  ends_at_.erase(name);
  out_of_service_.erase(name);
  ++removed_;
}

std::string MissionPlanner::setInService(const std::string& name, bool in_service)
{
  if (std::none_of(vehicles_.begin(), vehicles_.end(), [&](const VehicleStatus& v) { return v.name == name; }))
    return "unknown vehicle '" + name + "' (not in the fleet, or broken down)";
  if (in_service)
    out_of_service_.erase(name);
  else
    out_of_service_.insert(name);
  return "";
}

std::string MissionPlanner::adopt(const HeldMission& held)
{
  const Mission& mission = book_.plan().missions.at(static_cast<std::size_t>(held.mission));
  std::string change;
  if (book_.state(held.mission) == MissionState::Pending)
  {
    book_.assign(held.mission);
    change = "mission " + std::to_string(held.mission) + " is held by " + held.vehicle + ": assigned";
  }
  // Its last mission (the next one, if it has two) says where it ends and what it holds.
  mission_of_[held.vehicle] = held.mission;
  ends_at_[held.vehicle] = full_graph_.findStation(mission.truck);
  if (held.input != map_processing::kNoNode)
    input_of_[held.mission] = held.input;
  return change;
}

std::vector<std::string> MissionPlanner::reconcile(const std::vector<HeldMission>& held)
{
  std::vector<std::string> changes;
  std::set<MissionId> holds;
  for (const HeldMission& h : held)
  {
    if (h.mission < 0 || static_cast<std::size_t>(h.mission) >= book_.plan().missions.size())
    {
      changes.push_back(h.vehicle + " holds mission " + std::to_string(h.mission) + ", which no order has: ignored");
      continue;
    }
    holds.insert(h.mission);
    try
    {
      std::string change = adopt(h);
      if (!change.empty())
        changes.push_back(std::move(change));
    }
    catch (const std::logic_error& e)  // e.g. of a loading group not yet released: a record to doubt, not to die of
    {
      changes.push_back(h.vehicle + " holds mission " + std::to_string(h.mission) + ", not taken: " + e.what());
    }
  }
  for (const Mission& mission : book_.plan().missions)
    if (book_.state(mission.id) == MissionState::Assigned && holds.count(mission.id) == 0)
    {
      book_.unassign(mission.id);
      changes.push_back("mission " + std::to_string(mission.id) + " is held by no vehicle: pending again");
    }
  return changes;
}

void MissionPlanner::setBlocked(const std::vector<map_processing::NodeId>& nodes,
                                const std::vector<map_processing::ArcId>& arcs)
{
  std::vector<map_processing::NodeId> sorted_nodes = nodes;
  std::vector<map_processing::ArcId> sorted_arcs = arcs;
  std::sort(sorted_nodes.begin(), sorted_nodes.end());
  std::sort(sorted_arcs.begin(), sorted_arcs.end());
  if (sorted_nodes == blocked_nodes_ && sorted_arcs == blocked_arcs_)
    return;
  blocked_nodes_ = std::move(sorted_nodes);
  blocked_arcs_ = std::move(sorted_arcs);
  still_to_drive_.clear();  // measured on the graph before
  if (nodes.empty() && arcs.empty())
  {
    closed_.reset();
    graph_ = &full_graph_;
    paths_ = std::make_unique<map_processing::PathCache>(*graph_);
    return;
  }
  closed_ = std::make_unique<map_processing::LaneGraph>(full_graph_.closed(nodes, arcs));
  graph_ = closed_.get();
  paths_ = std::make_unique<map_processing::PathCache>(*graph_);
}

void MissionPlanner::updateVehicle(const VehicleStatus& status)
{
  VehicleStatus known = status;
  if (status.idle)
  {
    mission_of_.erase(status.name);
    ends_at_.erase(status.name);
  }
  else if (ends_at_.count(status.name) > 0)
  {
    known.from = ends_at_.at(status.name);  // busy with our mission: it starts the next one at its truck
    // Weighed in time, it is free only once it gets there: a vehicle idle at a truck is not worse than one that
    // will end at that truck in two minutes (counted as 0 m, it left idle vehicles without work while missions
    // waited for busy ones: S2 seed 1, agv_4 idle at Truck-1 from 239 to 292 s with two missions pending).
    if (time_)
      known.remaining_m = stillToDrive(status.name, status.from);
  }
  const auto it =
    std::find_if(vehicles_.begin(), vehicles_.end(), [&](const VehicleStatus& v) { return v.name == status.name; });
  if (it == vehicles_.end())
    vehicles_.push_back(known);
  else
    *it = known;
}

bool MissionPlanner::holdsEarlyMission(const std::string& vehicle) const
{
  const auto it = mission_of_.find(vehicle);
  if (it == mission_of_.end())
    return false;
  const MissionState state = book_.state(it->second);
  return (state == MissionState::Assigned || state == MissionState::Picked) && !book_.mayDeliver(it->second);
}

bool MissionPlanner::dispatchable(const VehicleStatus& vehicle) const
{
  // A busy vehicle takes its next mission only if its current one can finish: one carrying a pallet of a later
  // stop waits for the earlier pallets, and if it had one of them as its next mission nobody would ever bring it.
  return inService(vehicle.name) &&
         (vehicle.idle || (dispatch_busy_ && vehicle.takes_next && !holdsEarlyMission(vehicle.name)));
}

std::size_t MissionPlanner::vehiclesHoldingEarlyMissions() const
{
  std::size_t early = 0;
  for (const auto& [vehicle, mission] : mission_of_)
    early += holdsEarlyMission(vehicle) ? 1 : 0;
  return early;
}

std::vector<Dispatch> MissionPlanner::assignAmong(const std::vector<MissionId>& missions, std::size_t max_pairs,
                                                  bool holders_out)
{
  std::vector<Dispatch> dispatched;
  if (missions.empty() || max_pairs == 0)
    return dispatched;
  // Busy vehicles take part (from the end of their mission), so the plan looks ahead; only idle
  // vehicles' pairs are dispatched now (X_t). Vehicles out of service take no part: planned in, they would win
  // missions that then wait for nobody.
  std::vector<std::size_t> index;  // candidates[i] is vehicles_[index[i]]
  std::vector<VehicleStatus> candidates;
  std::vector<VehicleStatus> weighed = vehicles_;  // each one's pace against the whole fleet's
  weighPaces(weighed);
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
    if (inService(vehicles_[v].name) && (!holders_out || !holdsEarlyMission(vehicles_[v].name)))
    {
      index.push_back(v);
      candidates.push_back(weighed[v]);
    }
  if (candidates.empty())
    return dispatched;
  const std::optional<TimeCosts> time = time_ ? std::optional<TimeCosts>(timeCosts()) : std::nullopt;
  paths_->trim();  // no answer of the cache is in use between dispatches
  const AssignmentProblem problem(*graph_, book_.plan(), candidates, missions, time ? &*time : nullptr, paths_.get());

  // Nobody can ever do it: report rather than keep it pending forever.
  for (std::size_t k = 0; k < missions.size(); ++k)
  {
    bool reachable = false;
    for (std::size_t i = 0; i < candidates.size() && !reachable; ++i)
      reachable = std::isfinite(problem.costs()(i, k));
    if (!reachable && candidates.size() == vehicles_.size())  // every vehicle asked
    {
      const Mission& m = book_.plan().missions[missions[k]];
      book_.markUndeliverable(missions[k], "no vehicle can reach a Loading station of type " + m.pallet_type +
                                             " and then " + m.truck +
                                             (closed_ ? " round the vehicles broken down" : ""));
    }
  }

  const Decision decision = strategy_->assign(problem);
  for (std::size_t i = 0; i < decision.size() && dispatched.size() < max_pairs; ++i)
  {
    const int k = decision[i];
    if (k < 0 || !dispatchable(candidates[i]) || book_.state(missions[k]) != MissionState::Pending)
      continue;
    const PairRoute& route = problem.route(i, static_cast<std::size_t>(k));
    book_.assign(missions[k]);
    input_of_[missions[k]] = route.input;
    mission_of_[candidates[i].name] = missions[k];
    ends_at_[candidates[i].name] = route.output;
    dispatched.push_back({candidates[i].name, missions[k], route.input, route.output, route.length});
    // Until the vehicle reports, it is busy and its next mission would start at the truck.
    VehicleStatus& vehicle = vehicles_[index[i]];
    vehicle.remaining_m = route.length;  // it counts what a busy vehicle still had to do
    vehicle.idle = false;
    vehicle.takes_next = false;
    vehicle.from = route.output;
  }
  return dispatched;
}

std::vector<Dispatch> MissionPlanner::dispatch()
{
  // Missions found undeliverable finish their group, which may release the next: plan again until none is.
  std::vector<Dispatch> dispatched;
  for (;;)
  {
    const std::size_t before = book_.count(MissionState::Undeliverable);
    for (const Dispatch& d : dispatchOnce())
      dispatched.push_back(d);
    if (book_.count(MissionState::Undeliverable) == before)
      return dispatched;
  }
}

std::vector<Dispatch> MissionPlanner::dispatchOnce()
{
  if (vehicles_.empty() && removed_ > 0)
  {
    // Nobody is left to carry anything: report every mission still to do (marking a group finished releases
    // the next).
    for (std::vector<MissionId> left = book_.assignable(); !left.empty(); left = book_.assignable())
      for (MissionId id : left)
        book_.markUndeliverable(id, "every vehicle has broken down");
    return {};
  }
  if (std::none_of(vehicles_.begin(), vehicles_.end(), [&](const VehicleStatus& v) { return dispatchable(v); }))
    return {};
  std::vector<MissionId> current, early;
  for (MissionId id : book_.assignable())
    (book_.mayDeliver(id) ? current : early).push_back(id);

  // A vehicle holding an early pallet ends its mission only after the current groups are delivered:
  // it cannot be the one to carry them next. Planned in, it would keep a current mission from an
  // idle vehicle, and the two would wait for each other for ever.
  std::vector<Dispatch> dispatched = assignAmong(current, vehicles_.size(), true);
  // Early pallets wait on their vehicles; keep one vehicle free of them so that the current
  // groups always have someone to carry them.
  // Of the vehicles in service: one out of service would count as the free one and never come.
  const std::size_t held = vehiclesHoldingEarlyMissions();
  const std::size_t serving = static_cast<std::size_t>(
    std::count_if(vehicles_.begin(), vehicles_.end(), [&](const VehicleStatus& v) { return inService(v.name); }));
  const std::size_t cap = serving > 1 + held ? serving - 1 - held : 0;
  for (const Dispatch& d : assignAmong(early, cap, false))
    dispatched.push_back(d);
  return dispatched;
}

}  // namespace mission_planner
