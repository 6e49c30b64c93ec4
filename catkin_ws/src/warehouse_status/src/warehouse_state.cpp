#include "warehouse_status/warehouse_state.h"

#include <warehouse_model/loading_order.h>
#include <warehouse_model/lower_bound.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace warehouse_status
{
namespace
{
std::string missionName(long id)
{
  return "mission " + std::to_string(id);
}

const char* kindName(PalletKind kind)
{
  switch (kind)
  {
    case PalletKind::Produced:
      return "PRODUCED";
    case PalletKind::Picked:
      return "PICKED";
    case PalletKind::Delivered:
      return "DELIVERED";
    case PalletKind::Undeliverable:
      return "UNDELIVERABLE";
    case PalletKind::Returned:
      return "RETURNED";
    case PalletKind::Stranded:
      return "STRANDED";
  }
  return "?";
}

}  // namespace

const char* modeName(VehicleMode mode)
{
  switch (mode)
  {
    case VehicleMode::Idle:
      return "idle";
    case VehicleMode::Moving:
      return "moving";
    case VehicleMode::Waiting:
      return "waiting";
    case VehicleMode::Lifting:
      return "lifting";
    case VehicleMode::Fault:
      return "fault";
    case VehicleMode::Offline:
      return "offline";
  }
  return "?";
}

const char* phaseName(MissionPhase phase)
{
  switch (phase)
  {
    case MissionPhase::Pending:
      return "pending";
    case MissionPhase::Active:
      return "active";
    case MissionPhase::Done:
      return "done";
    case MissionPhase::Undeliverable:
      return "undeliverable";
  }
  return "?";
}

const char* visitStateName(VisitState state)
{
  switch (state)
  {
    case VisitState::Waiting:
      return "waiting";
    case VisitState::Loading:
      return "loading";
    case VisitState::Left:
      return "left";
  }
  return "?";
}

WarehouseState::WarehouseState(double production_delay_s, double deadlock_timeout_s) : stall_(deadlock_timeout_s)
{
  timing_.production_delay_s = production_delay_s;
}

std::string WarehouseState::reject(const std::string& why)
{
  ++rejected_;
  return why;
}

std::string WarehouseState::applyGraph(const map_processing::LaneGraph& graph, const std::string& map_name)
{
  if (graph_)
    return reject("graph: already known (" + map_name_ + "), ignored");
  graph_ = std::make_unique<map_processing::LaneGraph>(graph);
  timing_.vehicle = graph.motion();
  map_name_ = map_name;
  for (const map_processing::LaneNode& node : graph_->nodes())
    if (node.kind == map_processing::NodeKind::Loading)
    {
      StationView& station = stations_[node.name];
      station.name = node.name;
      station.pallet_type = node.pallet_type;
      station.node = node.id;
    }
    else if (node.kind == map_processing::NodeKind::Unloading)
    {
      TruckView& truck = trucks_[node.name];
      truck.name = node.name;
      truck.node = node.id;
    }
  return "";
}

void WarehouseState::learnMission(const mission_planner::Mission& mission)
{
  missions_[mission.id] = mission;
  phases_.emplace(mission.id, MissionPhase::Pending);
  if (!trucks_.count(mission.truck))
    trucks_[mission.truck].name = mission.truck;
}

std::string WarehouseState::applyPlan(const std::vector<mission_planner::Mission>& missions,
                                      const std::map<std::string, std::string>& sources)
{
  if (missions.empty())
    return reject("missions: an empty plan, ignored");
  std::set<long> in_visits;
  for (const auto& [name, truck] : trucks_)
    for (const TruckVisitView& visit : truck.visits)
      in_visits.insert(visit.missions.begin(), visit.missions.end());
  std::map<std::string, TruckVisitView> first;
  for (const mission_planner::Mission& mission : missions)
  {
    learnMission(mission);
    if (in_visits.count(mission.id))
      continue;
    TruckVisitView& visit = first[mission.truck];
    const auto source = sources.find(mission.truck);
    visit.source = source != sources.end() ? source->second : "orders at start";
    visit.missions.push_back(mission.id);
  }
  for (auto& [truck, visit] : first)
  {
    std::vector<TruckVisitView>& visits = trucks_[truck].visits;
    visits.insert(visits.begin(), std::move(visit));  // the orders a run starts with load first
  }
  ordered_ = std::max(ordered_, static_cast<int>(missions.size()));
  return "";
}

std::string WarehouseState::applyOrder(const std::string& truck, const TruckVisitView& visit)
{
  if (truck.empty() || visit.missions.empty())
    return reject("accepted_orders: " + visit.source + ": no truck or no mission, ignored");
  if (!std::isfinite(visit.announced_s))
    return reject("accepted_orders: " + visit.source + ": no time it was accepted, ignored");
  for (const auto& [name, view] : trucks_)
    for (const TruckVisitView& known : view.visits)
      for (long id : visit.missions)
        if (std::find(known.missions.begin(), known.missions.end(), id) != known.missions.end())
          return reject("accepted_orders: " + visit.source + ": " + missionName(id) + " is already in " + known.source +
                        " (" + name + "), ignored");
  TruckView& view = trucks_[truck];
  view.name = truck;
  view.visits.push_back(visit);
  now_ = std::max(now_, visit.announced_s);
  return "";
}

std::vector<VisitProgress> WarehouseState::visitProgress(const TruckView& truck) const
{
  std::vector<VisitProgress> progress;
  bool earlier_open = false;
  for (const TruckVisitView& visit : truck.visits)
  {
    VisitProgress p;
    double last = 0.0;
    bool all_settled = true;
    for (long id : visit.missions)
    {
      const MissionPhase state = phase(id);
      p.loaded += state == MissionPhase::Done;
      p.undeliverable += state == MissionPhase::Undeliverable;
      const auto at = settled_at_.find(id);
      if (state == MissionPhase::Done || state == MissionPhase::Undeliverable)
        last = std::max(last, at != settled_at_.end() ? at->second : now_);
      else
        all_settled = false;
    }
    if (all_settled)
    {
      p.state = VisitState::Left;
      p.left_s = last;
    }
    else
      p.state = earlier_open ? VisitState::Waiting : VisitState::Loading;
    earlier_open = earlier_open || !all_settled;
    progress.push_back(p);
  }
  return progress;
}

void WarehouseState::setLifelong(double duration_s, double warmup_s)
{
  duration_s_ = duration_s;
  warmup_s_ = warmup_s;
}

bool WarehouseState::runOver() const
{
  return lifelong() ? std::max(now_, clock_) >= duration_s_ : allDone();
}

std::optional<warehouse_model::LifelongMetrics> WarehouseState::lifelongMetrics() const
{
  const double end = std::min(std::max(now_, clock_), duration_s_);
  if (!lifelong() || !(end > warmup_s_) || vehicles_.empty())
    return std::nullopt;
  std::vector<warehouse_model::OrderRecord> orders;
  for (const auto& [name, truck] : trucks_)
    for (const TruckVisitView& visit : truck.visits)
      orders.push_back({visit.announced_s, std::vector<int>(visit.missions.begin(), visit.missions.end())});
  std::map<int, double> delivered;
  for (const warehouse_model::Delivery& delivery : deliveries_)
    if (delivery.time <= end)
      delivered[delivery.pallet] = delivery.time;
  // Each vehicle's idle seconds within the window, from its last reports at or before the window's ends.
  const auto idleAt = [](const VehicleView& view, double t)
  {
    double idle = 0.0;
    for (const VehicleSample& sample : view.samples)
      if (sample.time <= t)
        idle = sample.idle_s;
    return idle;
  };
  double idle = 0.0;
  for (const auto& [name, view] : vehicles_)
    idle += idleAt(view, end) - idleAt(view, warmup_s_);
  return warehouse_model::lifelongMetrics(orders, delivered, warmup_s_, end, idle, vehicles_.size());
}

std::string WarehouseState::applyMissionStatus(const MissionProgress& status, double time)
{
  if (time < progress_stamp_)
    return reject("mission_status: out of order (t=" + std::to_string(time) + " < " + std::to_string(progress_stamp_) +
                  "), ignored");
  progress_stamp_ = time;
  now_ = std::max(now_, time);
  progress_ = status;
  for (const mission_planner::Mission& mission : status.missions_pending)
  {
    learnMission(mission);
    MissionPhase& phase = phases_[mission.id];
    if (phase == MissionPhase::Active)  // given back: pending again
      phase = MissionPhase::Pending;
  }
  ordered_ =
    std::max<int>(ordered_, static_cast<int>(status.pending + status.active + status.done + status.undeliverable));
  return "";
}

std::string WarehouseState::applyAssignment(const AssignmentReport& assignment, double time)
{
  if (assignment.vehicle.empty())
    return reject("assignment: no vehicle, ignored");
  auto stamp = assignment_stamps_.find(assignment.vehicle);
  if (stamp != assignment_stamps_.end() && time < stamp->second)
    return reject("assignment to " + assignment.vehicle + ": out of order, ignored");
  const long id = assignment.mission.id;
  const auto phase = phases_.find(id);
  if (phase != phases_.end() && (phase->second == MissionPhase::Done || phase->second == MissionPhase::Undeliverable))
    return reject("assignment of " + missionName(id) + " to " + assignment.vehicle + ": already " +
                  phaseName(phase->second) + ", ignored");
  assignment_stamps_[assignment.vehicle] = time;
  now_ = std::max(now_, time);
  learnMission(assignment.mission);
  phases_[id] = MissionPhase::Active;
  return "";
}

double WarehouseState::graphDistance(map_processing::NodeId from, map_processing::NodeId to) const
{
  if (!graph_ || from >= graph_->nodes().size() || to >= graph_->nodes().size() || from == to)
    return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (map_processing::ArcId arc : graph_->outArcs(from))
    if (graph_->otherEnd(arc, from) == to)
      best = std::min(best, graph_->arc(arc).length);
  if (!std::isfinite(best))
    best = graph_->shortestPath(from, to).length;
  return std::isfinite(best) ? best : 0.0;
}

std::string WarehouseState::applyVehicleState(const VehicleReport& report, double time)
{
  if (report.vehicle.empty())
    return reject("vehicle_states: a vehicle without a name, ignored");
  VehicleView& view = vehicles_[report.vehicle];
  if (time < view.stamp)
    return reject("vehicle_states of " + report.vehicle + ": out of order (t=" + std::to_string(time) + " < " +
                  std::to_string(view.stamp) + "), ignored");
  // The scheduler knows vehicles at nodes only; without a reported odometer the lanes between
  // the nodes it reports are what the vehicle drove.
  if (view.stamp < 0.0 || report.last_node != view.last.last_node || report.moving_s > view.last.moving_s)
    last_activity_ = std::max(last_activity_, time);
  if (report.distance_m > 0.0)
    view.distance_m = report.distance_m;
  else if (view.stamp >= 0.0 && report.last_node != view.last.last_node)
    view.distance_m += graphDistance(view.last.last_node, report.last_node);
  view.last = report;
  view.stamp = time;
  now_ = std::max(now_, time);
  VehicleSample sample{time, view.distance_m, report.idle_s, report.waiting_s};
  if (!view.samples.empty() && view.samples.back().time == time)
    view.samples.back() = sample;
  else
    view.samples.push_back(sample);
  checkDeadlock(time);
  return "";
}

void WarehouseState::checkDeadlock(double time)
{
  if (stall_.check(time, palletsOrdered() > 0 && !allDone(), last_activity_))
    ++deadlocks_;
}

void WarehouseState::fillFromMission(PalletReport& event) const
{
  const auto mission = missions_.find(event.mission_id);
  if (mission == missions_.end())
    return;
  if (event.pallet_type.empty())
    event.pallet_type = mission->second.pallet_type;
  if (event.truck.empty())
    event.truck = mission->second.truck;
  if (event.station.empty())
  {
    if (event.kind == PalletKind::Delivered)
      event.station = event.truck;
    else
      for (const auto& [name, station] : stations_)
        if (station.pallet_type == event.pallet_type)
        {
          event.station = name;
          break;
        }
  }
}

std::string WarehouseState::applyPalletEvent(const PalletReport& reported, double time)
{
  if (reported.mission_id < 0)
    return reject(std::string("pallet_events: ") + kindName(reported.kind) + " without a mission, ignored");
  PalletReport event = reported;
  fillFromMission(event);
  const long id = event.mission_id;
  const std::string what = std::string("pallet_events: ") + kindName(event.kind) + " of " + missionName(id);
  if (event.kind == PalletKind::Delivered && event.truck.empty())
    return reject(what + ": no truck (unknown mission), ignored");
  const auto stamp = pallet_stamps_.find(id);
  if (stamp != pallet_stamps_.end() && time < stamp->second)
    return reject(what + ": out of order (t=" + std::to_string(time) + " < " + std::to_string(stamp->second) +
                  "), ignored");
  std::set<PalletKind>& seen = kinds_seen_[id];
  if (event.kind == PalletKind::Stranded)
  {
    if (!seen.count(PalletKind::Picked) || seen.count(PalletKind::Delivered) || seen.count(PalletKind::Undeliverable))
      return reject(what + ": not on a vehicle, ignored");
    seen.erase(PalletKind::Picked);  // the mission is picked anew, with another pallet
  }
  else if (event.kind == PalletKind::Returned)
  {
    // Given back twice is possible; the same report twice is not.
    const auto last = last_returned_.find(id);
    if (last != last_returned_.end() && last->second == std::make_pair(event.vehicle, time))
      return reject(what + ": duplicate, ignored");
    last_returned_[id] = {event.vehicle, time};
  }
  else if (seen.count(event.kind))
    return reject(what + ": duplicate, ignored");
  if ((event.kind == PalletKind::Delivered || event.kind == PalletKind::Undeliverable) &&
      (seen.count(PalletKind::Delivered) || seen.count(PalletKind::Undeliverable)))
    return reject(what + ": already settled, ignored");
  if (event.kind != PalletKind::Stranded)
    seen.insert(event.kind);
  pallet_stamps_[id] = time;
  now_ = std::max(now_, time);
  last_activity_ = std::max(last_activity_, time);

  auto vehicle = vehicles_.find(event.vehicle);
  switch (event.kind)
  {
    case PalletKind::Produced:
      if (stations_.count(event.station))
        ++stations_[event.station].produced;
      break;
    case PalletKind::Picked:
      if (stations_.count(event.station))
        ++stations_[event.station].picked;
      if (vehicle != vehicles_.end())
        vehicle->second.pallet = id;
      phases_[id] = MissionPhase::Active;
      break;
    case PalletKind::Delivered:
    {
      const auto mission = missions_.find(id);
      TruckView& truck = trucks_[event.truck];
      truck.name = event.truck;
      truck.loaded.push_back(
        {id, event.pallet_type, mission != missions_.end() ? mission->second.stop : 0, time, event.vehicle});
      warehouse_model::Delivery delivery;
      delivery.truck = event.truck;
      delivery.pallet_type = event.pallet_type;
      delivery.pallet = static_cast<int>(id);
      delivery.vehicle = static_cast<std::size_t>(std::distance(vehicles_.begin(), vehicle));
      delivery.time = time;
      deliveries_.push_back(delivery);
      settled_at_[id] = time;
      if (vehicle != vehicles_.end())
        vehicle->second.pallet = -1;
      phases_[id] = MissionPhase::Done;
      break;
    }
    case PalletKind::Undeliverable:
      phases_[id] = MissionPhase::Undeliverable;
      settled_at_[id] = time;
      break;
    case PalletKind::Returned:
      if (vehicle != vehicles_.end() && vehicle->second.pallet == id)
        vehicle->second.pallet = -1;
      phases_[id] = MissionPhase::Pending;
      break;
    case PalletKind::Stranded:
      phases_[id] = MissionPhase::Pending;  // the pallet stays on the broken-down vehicle
      break;
  }
  return "";
}

std::string WarehouseState::applyCollision(const CollisionReport& collision, double time)
{
  if (collision.a.empty() || collision.b.empty())
    return reject("collision: a side without a name, ignored");
  const auto pair = std::minmax(collision.a, collision.b);
  const auto key = std::make_pair(pair.first, pair.second);
  const auto last = collision_stamps_.find(key);
  if (last != collision_stamps_.end())
  {
    if (time == last->second)
      return reject("collision " + key.first + "/" + key.second + ": duplicate, ignored");
    if (time < last->second)
      return reject("collision " + key.first + "/" + key.second + ": out of order, ignored");
  }
  collision_stamps_[key] = time;
  now_ = std::max(now_, time);
  ++collisions_;
  return "";
}

MissionPhase WarehouseState::phase(long mission) const
{
  const auto found = phases_.find(mission);
  return found == phases_.end() ? MissionPhase::Pending : found->second;
}

int WarehouseState::palletsOrdered() const
{
  return std::max(ordered_, static_cast<int>(missions_.size()));
}

bool WarehouseState::allDone() const
{
  return progress_stamp_ >= 0.0 && progress_.pending == 0 && progress_.active == 0 &&
         progress_.done + progress_.undeliverable > 0;
}

mission_planner::MissionPlan WarehouseState::plan() const
{
  mission_planner::MissionPlan plan;
  for (const auto& [id, mission] : missions_)
  {
    plan.missions.push_back(mission);
    std::vector<mission_planner::LoadingGroup>& groups = plan.groups[mission.truck];
    if (mission.group >= 0 && static_cast<std::size_t>(mission.group) >= groups.size())
      groups.resize(static_cast<std::size_t>(mission.group) + 1);
    if (mission.group >= 0)
    {
      groups[static_cast<std::size_t>(mission.group)].stop = mission.stop;
      groups[static_cast<std::size_t>(mission.group)].missions.push_back(mission.id);
    }
  }
  return plan;
}

std::map<std::string, int> WarehouseState::orderViolations() const
{
  // The monitor's rule (warehouse_model::LoadingOrder): each delivery must be of a type its truck's first
  // unfinished group still lacks; a mission reported undeliverable is no longer expected.
  warehouse_model::LoadingOrder order(plan());
  for (const auto& [id, phase] : phases_)
    if (phase == MissionPhase::Undeliverable)
      order.giveUp(id);
  std::map<std::string, int> violations;
  for (const warehouse_model::Delivery& delivery : deliveries_)
  {
    int& count = violations[delivery.truck];
    if (order.deliver(delivery.truck, delivery.pallet_type) != warehouse_model::LoadingOrder::Verdict::Taken)
      ++count;
  }
  return violations;
}

std::map<std::string, std::string> WarehouseState::loadingSequences() const
{
  return warehouse_model::loadingSequences(deliveries_, plan());
}

LiveMetrics WarehouseState::metrics() const
{
  LiveMetrics live;
  warehouse_model::RunMetrics& m = live.run;
  m.pallets = static_cast<int>(deliveries_.size());
  m.time_s = now_;
  if (!deliveries_.empty())
  {
    m.time_s = 0.0;
    for (const warehouse_model::Delivery& delivery : deliveries_)
      m.time_s = std::max(m.time_s, delivery.time);
  }
  const double n = static_cast<double>(vehicles_.size());
  for (const auto& [name, view] : vehicles_)
  {
    // The last report at or before time_s, as warehousim reads them when the last pallet is delivered.
    const VehicleSample* at = nullptr;
    for (const VehicleSample& sample : view.samples)
      if (sample.time <= m.time_s)
        at = &sample;
    if (!at)
      continue;
    m.distance_m += at->distance_m;
    warehouse_model::addVehicleShares(m, at->idle_s, at->waiting_s, n);
  }
  m.collisions = collisions_;
  m.deadlocks = deadlocks_;
  for (const auto& [truck, count] : orderViolations())
    m.order_violations += count;
  if (graph_ && !missions_.empty() && !vehicles_.empty() && !lifelong())  // bounds on a makespan: none in lifelong
  {
    m.lb_s = warehouse_model::timeLowerBound(*graph_, plan(), timing_, vehicles_.size());
    // Depends on the order and the fleet only: computed once for each.
    const std::pair<std::size_t, std::size_t> key{missions_.size(), vehicles_.size()};
    if (tight_for_ != key)
    {
      tight_ = warehouse_model::tightTimeLowerBound(*graph_, plan(), timing_, vehicles_.size()).value();
      tight_for_ = key;
    }
    m.lb_tight_s = tight_;
  }
  m.loading = loadingSequences();
  live.pallets_ordered = palletsOrdered();
  live.complete =
    allDone() && m.pallets == live.pallets_ordered && m.collisions == 0 && m.order_violations == 0 && m.deadlocks == 0;
  return live;
}

}  // namespace warehouse_status
