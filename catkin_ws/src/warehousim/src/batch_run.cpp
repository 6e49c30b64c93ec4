#include "warehousim/batch_run.h"

#include <goto_protocol/message.h>
#include <mission_planner/mission_planner.h>
#include <task_scheduler/resource_well_formed.h>
#include <task_scheduler/task_scheduler.h>
#include <warehouse_model/lower_bound.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "warehousim/monitor.h"
#include "warehousim/sim_world.h"
#include "warehousim/vehicle_faults.h"

namespace warehousim
{
namespace
{
constexpr int kWireDecimals = 3;  ///< metres on the GoTo wire (goto_protocol/README.md; GotoServer sends paths so)

/// The scheduler's commands, straight into the simulated vehicles: their paths as the GoTo wire carries them
/// (to the millimetre), so that a batch run takes the same decisions as a run through TCP and the ROS graph.
class InProcessLink : public task_scheduler::VehicleLink
{
public:
  InProcessLink(SimWorld& world, const std::map<std::string, std::size_t>& index)
    : world_(world), index_(index), held_(index.size())
  {
  }
  std::uint64_t sendGoto(const task_scheduler::GotoCommand& command) override
  {
    map_processing::Polyline path = command.path;
    for (map_processing::Point2& p : path)
    {
      goto_protocol::parseNumber(goto_protocol::formatNumber(p.x, kWireDecimals), p.x);
      goto_protocol::parseNumber(goto_protocol::formatNumber(p.y, kWireDecimals), p.y);
    }
    const std::size_t v = index_.at(command.vehicle);
    PathCommand goal{command.node, std::move(path), command.stop, ++seq_};
    deliver(v, [this, v, goal]() { world_.goTo(v, goal); });
    return seq_;
  }
  std::uint64_t sendLift(const std::string& vehicle, bool up) override
  {
    const std::size_t v = index_.at(vehicle);
    const std::uint64_t ref = ++seq_;
    deliver(v, [this, v, up, ref]() { world_.lift(v, up, ref); });
    return seq_;
  }
  /// A cut link (vehicle_faults.h offline): commands wait for it, in order, as a resumed session sends them.
  void setDown(std::size_t v, bool down)
  {
    if (held_[v].down == down)
      return;
    held_[v].down = down;
    if (!down)
      for (const std::function<void()>& command : std::exchange(held_[v].commands, {}))
        command();
  }
  bool down(std::size_t v) const { return held_[v].down; }
  /// A vehicle whose bridge is down (vehicle_faults.h restart): there is no session, commands for it are lost
  /// (the scheduler sends them again once a new session is up), as sending to an absent session fails.
  void setAbsent(std::size_t v, bool absent) { held_[v].absent = absent; }

private:
  struct Held
  {
    bool down = false;
    bool absent = false;
    std::vector<std::function<void()>> commands;
  };
  void deliver(std::size_t v, std::function<void()> command)
  {
    if (held_[v].absent)
      return;
    if (held_[v].down)
      held_[v].commands.push_back(std::move(command));
    else
      command();
  }

  SimWorld& world_;
  const std::map<std::string, std::size_t>& index_;
  std::vector<Held> held_;
  std::uint64_t seq_ = 0;
};

/// The scheduler's pallet events, straight into the planner.
class PlannerFeed : public task_scheduler::SchedulerListener
{
public:
  explicit PlannerFeed(mission_planner::MissionPlanner& planner) : planner_(planner) {}
  void onPicked(const std::string&, int mission, double) override { planner_.picked(mission); }
  void onDelivered(const std::string&, int mission, double time) override
  {
    planner_.delivered(mission);
    delivered_ = true;
    delivered_at_[mission] = time;
  }
  void onMissionFailed(const std::string&, int mission, const std::string&, double) override
  {
    planner_.returned(mission);
  }
  void onStranded(const std::string&, int mission, const std::string& reason, double) override
  {
    planner_.stranded(mission, reason);
  }
  /// Whether a delivery happened since the last call (a loading group may have advanced).
  bool takeDelivered() { return std::exchange(delivered_, false); }
  /// Every mission delivered, and when.
  const std::map<int, double>& deliveredAt() const { return delivered_at_; }

private:
  mission_planner::MissionPlanner& planner_;
  bool delivered_ = false;
  std::map<int, double> delivered_at_;
};

}  // namespace

void feedVehicles(mission_planner::MissionPlanner& planner, const std::vector<task_scheduler::VehicleReport>& reports)
{
  std::vector<map_processing::NodeId> nodes;
  std::vector<map_processing::ArcId> arcs;
  for (const task_scheduler::VehicleReport& report : reports)
  {
    if (report.broken)
    {
      planner.removeVehicle(report.id);
      nodes.insert(nodes.end(), report.blocked_nodes.begin(), report.blocked_nodes.end());
      arcs.insert(arcs.end(), report.blocked_arcs.begin(), report.blocked_arcs.end());
      continue;
    }
    mission_planner::VehicleStatus status{report.id, report.last_node, 0.0, report.mission < 0,
                                          report.mission >= 0 && report.next_mission < 0};
    status.driven_m = report.distance_m;
    status.moving_s = report.metrics.moving_s;
    planner.updateVehicle(status);
  }
  planner.setBlocked(nodes, arcs);
}

void selectSupervisor(RunConfig& config, const std::string& supervisor)
{
  config.scheduler.supervisor = supervisor;
  const bool tpg = supervisor == "tpg";
  // Idle vehicles only, with every supervisor: giving busy ones their next mission early is slower with tpg too
  // (10 seeds of S1-S3: 694/690/637 s against 702/709/720; 120 generated halls: time / lb_tight 1.443 against
  // 1.451, tools/compare_options.sh), as it commits a mission before it is known who frees up first.
  config.planner.dispatch_busy = false;
  config.planner.cost = tpg ? "time" : "distance";
  // With tpg a truck's next group may be fetched once its earlier pallets are all picked (120 generated halls:
  // time / lb_tight 1.44 against 1.53 waiting for the delivery, better on 61, worse on 16; S2 690 s against 750).
  config.planner.release = tpg ? "on_pickup" : "on_group_done";
}

RunResult runBatch(const map_processing::LaneGraph& lanes, const mission_planner::MissionPlan& plan,
                   const RunConfig& config)
{
  // The planner and the scheduler plan with the motion the world simulates: the lane graph carries it to them, as
  // map_processing's message does in the ROS graph.
  map_processing::LaneGraph graph = lanes;
  graph.setMotion(config.sim.motion());
  const std::size_t count = config.vehicles ? config.vehicles : graph.stations(map_processing::NodeKind::Dock).size();
  const auto started = std::chrono::steady_clock::now();
  SimWorld world(graph, config.sim, count);
  Monitor monitor(plan, config.sim.deadlock_timeout_s, config.planner.release != "unordered");
  mission_planner::PlannerParams planner_params = config.planner;
  planner_params.seed = config.sim.seed;
  planner_params.production_delay_s = config.sim.production_delay_s;
  mission_planner::MissionPlanner planner(graph, plan, planner_params);
  std::map<std::string, std::size_t> index;
  for (std::size_t v = 0; v < count; ++v)
    index[world.vehicleName(v)] = v;
  InProcessLink link(world, index);
  PlannerFeed feed(planner);
  // What the trucks may take, as the scheduler learns it through ROS: from the planner's answers (its status, and
  // the flag of each assignment), not at the delivery that releases the next loading group.
  std::set<int> deliverable;
  task_scheduler::TaskScheduler scheduler(graph, config.scheduler, link, feed,
                                          [&](int mission) { return deliverable.count(mission) > 0; });
  RunResult result;
  const task_scheduler::ResourceWellFormedness well_formed = task_scheduler::wellFormed(scheduler.model());
  if (!well_formed.well_formed)
  {
    result.notes.push_back("resources " + well_formed.line);
    for (const std::string& detail : well_formed.details)
      result.notes.push_back("  " + detail);
  }
  for (const task_scheduler::CrampedEndpoint& cramped : scheduler.physical().cramped)
    result.notes.push_back(cramped.text);
  try
  {
    for (std::size_t v = 0; v < count; ++v)
      scheduler.addVehicle(world.vehicleName(v), world.dock(v), 0.0);
  }
  catch (const std::invalid_argument& e)  // a dock without room of its own is in another's way: say why
  {
    std::string why = e.what();
    for (const task_scheduler::CrampedEndpoint& cramped : scheduler.physical().cramped)
      why += "; " + cramped.text;
    throw std::invalid_argument(why);
  }

  // The planner sees every vehicle and dispatches the idle ones; what it decides goes straight to
  // the scheduler. Its inputs change only with lifts (a pallet picked or delivered, a vehicle
  // freed) and with its own missions taken up, so it plans exactly when the ROS graph's planner
  // answers a new revision of the scheduler's states (PlannerSync): after a lift, and again after
  // each non-empty dispatch. The two ways of running take the same decisions in the same order.
  const auto timed = [](std::vector<double>& into, auto&& call)
  {
    const auto start = std::chrono::steady_clock::now();
    call();
    into.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  // The scheduler's handling of one event; of that, what was not timed planning counts as granting.
  const auto handled = [&](auto&& call)
  {
    const double planning_before = scheduler.planningSeconds();
    timed(result.scheduling_s, call);
    result.grant_s.push_back(
      std::max(0.0, result.scheduling_s.back() - (scheduler.planningSeconds() - planning_before)));
  };
  const auto planAndAssign = [&](double now)
  {
    feedVehicles(planner, scheduler.reports(now));
    std::vector<mission_planner::Dispatch> dispatched;
    timed(result.assignment_s, [&] { dispatched = planner.dispatch(); });
    // The status first (mission_planner_ros: active missions whose truck may take the pallet), then the assignments.
    deliverable.clear();
    for (const mission_planner::Mission& mission : planner.book().plan().missions)
    {
      const mission_planner::MissionState state = planner.book().state(mission.id);
      if ((state == mission_planner::MissionState::Assigned || state == mission_planner::MissionState::Picked) &&
          planner.book().mayDeliver(mission.id))
        deliverable.insert(mission.id);
    }
    for (const mission_planner::Dispatch& d : dispatched)
      handled([&] { scheduler.assign(d.vehicle, {d.mission, d.input, d.output}, now); });
    return !dispatched.empty();
  };
  // After a delivery the vehicles the first answer left free head home before any further answer.
  const auto answer = [&](double now, bool poke)
  {
    bool more = planAndAssign(now);
    if (poke)
      handled([&] { scheduler.poke(now); });
    while (more)
      more = planAndAssign(now);
  };

  const auto take = [&](const SimEvent& event)
  {
    const std::string name = world.vehicleName(event.vehicle);
    if (event.kind == SimEvent::Kind::Arrived)
      return handled([&] { scheduler.onArrived(name, event.ref, world.now()); });
    handled([&] { scheduler.onLifted(name, event.ref, event.ok, event.reason, world.now()); });
    answer(world.now(), feed.takeDelivered());
  };
  // Cut links (vehicle_faults.h offline): the scheduler sees the vehicle offline, its reports wait for the link.
  const std::vector<VehicleFault> faults = parseFaults(config.sim.faults, count);
  std::vector<std::vector<SimEvent>> unsent(count);
  std::vector<char> broken(count, 0), restarted(count, 0);
  const auto links = [&]()
  {
    for (const VehicleFault& fault : faults)
    {
      // Its bridge dies: the session drops and the vehicle forgets its commands; when it is back, with a new
      // session, the scheduler sends the commands under way again and the vehicle joins them where it stands.
      const std::string name = world.vehicleName(fault.vehicle);
      if (fault.restart_s > 0.0 && !restarted[fault.vehicle] && world.now() >= fault.restart_at - 1e-9)
      {
        restarted[fault.vehicle] = 1;
        world.restart(fault.vehicle);
        link.setAbsent(fault.vehicle, true);
        scheduler.setOnline(name, false, world.now());
        answer(world.now(), false);  // a link going down or up is news to the planner, as through ROS
      }
      if (restarted[fault.vehicle] == 1 && world.now() >= fault.restart_at + fault.restart_s - 1e-9)
      {
        restarted[fault.vehicle] = 2;
        link.setAbsent(fault.vehicle, false);
        scheduler.reconnect(name, false, world.now());
        answer(world.now(), false);
      }
      if (fault.break_at >= 0.0 && world.now() >= fault.break_at - 1e-9 && !broken[fault.vehicle])
      {
        // It reports the FAULT and stops for good; what it would report from now on never comes.
        broken[fault.vehicle] = 1;
        scheduler.retire(name, "FAULT: broken down (injected)", world.now());
        answer(world.now(), false);
      }
      if (fault.offline_s <= 0.0)
        continue;
      const bool down =
        world.now() >= fault.offline_at - 1e-9 && world.now() < fault.offline_at + fault.offline_s - 1e-9;
      if (down == link.down(fault.vehicle))
        continue;
      link.setDown(fault.vehicle, down);
      scheduler.setOnline(name, !down, world.now());
      answer(world.now(), false);  // news to the planner, as through ROS
      if (!down)
        for (const SimEvent& event : std::exchange(unsent[fault.vehicle], {}))
          take(event);
    }
  };

  // Missions the planner reported undeliverable (after breakdowns) are not expected by the trucks any more.
  const auto tellMonitor = [&]()
  {
    if (!faults.empty())
      for (const mission_planner::Mission& mission : planner.book().plan().missions)
        if (planner.book().state(mission.id) == mission_planner::MissionState::Undeliverable)
          monitor.reported(mission.id);
  };
  // Lifelong: orders join the plan as they arrive (as submit_order does through ROS), and the run lasts its time.
  const bool lifelong = config.duration_s > 0.0;
  std::size_t arrived = 0;
  std::vector<warehouse_model::OrderRecord> records;
  double idle_at_warmup = -1.0;
  const auto fleetIdle = [&](double now)
  {
    double idle = 0.0;
    for (const task_scheduler::VehicleReport& report : scheduler.reports(now))
      idle += report.metrics.idle_s;
    return idle;
  };
  const auto arrivals = [&]()
  {
    bool news = false;
    for (; arrived < config.arrivals.size() && config.arrivals[arrived].at <= world.now() + 1e-9; ++arrived)
    {
      mission_planner::validateAgainstMap({config.arrivals[arrived].order}, graph);
      const std::vector<mission_planner::MissionId> ids = planner.addOrder(config.arrivals[arrived].order);
      records.push_back({config.arrivals[arrived].at, std::vector<int>(ids.begin(), ids.end())});
      news = true;
    }
    if (!news)
      return;
    monitor.extend(planner.book().plan());
    answer(world.now(), true);
  };
  const auto going = [&]()
  {
    if (world.now() >= config.max_time_s || monitor.deadlocks() > 0)
      return false;
    return lifelong ? world.now() < config.duration_s : !planner.book().complete() || arrived < config.arrivals.size();
  };
  answer(0.0, false);
  while (going())
  {
    if (lifelong && idle_at_warmup < 0.0 && world.now() >= config.warmup_s - 1e-9)
      idle_at_warmup = fleetIdle(world.now());
    arrivals();
    links();
    for (const SimEvent& event : world.step())
    {
      if (broken[event.vehicle])
        continue;
      if (link.down(event.vehicle))
        unsent[event.vehicle].push_back(event);
      else
        take(event);
    }
    tellMonitor();
    monitor.check(world, !planner.book().complete());
    if (scheduler.checkSilence(world.now()))
      answer(world.now(), false);
  }
  tellMonitor();
  if (!lifelong)
    monitor.finish(world);  // a lifelong run ends with orders under way: they are in lifelong->orders_open

  const mission_planner::MissionPlan& final_plan = planner.book().plan();
  warehouse_model::RunMetrics& m = result.metrics;
  result.complete = planner.book().complete();
  if (lifelong)
    result.lifelong = warehouse_model::lifelongMetrics(records, feed.deliveredAt(), config.warmup_s, world.now(),
                                                       fleetIdle(world.now()) - std::max(idle_at_warmup, 0.0), count);
  m.time_s = world.deliveries().empty() ? world.now() : world.deliveries().back().time;
  m.pallets = static_cast<int>(world.deliveries().size());
  for (std::size_t v = 0; v < count; ++v)
    m.distance_m += world.distance(v);
  for (const task_scheduler::VehicleReport& report : scheduler.reports(m.time_s))
  {
    const task_scheduler::VehicleMetrics& t = report.metrics;
    char line[256];
    std::snprintf(
      line, sizeof line,
      "%s moving_s=%.1f waiting_s=%.1f idle_s=%.1f grants=%zu denials=%zu longest_wait_s=%.1f distance_m=%.1f",
      report.id.c_str(), t.moving_s, t.waiting_s, t.idle_s, t.grants, t.denials, t.longest_wait_s,
      world.distance(index.at(report.id)));
    result.vehicles.push_back(line);
    warehouse_model::addVehicleShares(m, t.idle_s, t.waiting_s, static_cast<double>(count));
  }
  m.deadlocks = monitor.deadlocks();
  m.collisions = monitor.collisions();
  m.order_violations = monitor.orderViolations();
  m.lost_or_duplicated = monitor.lostOrDuplicated();
  if (!lifelong)  // bounds on a makespan: a lifelong run has none
  {
    m.lb_s = warehouse_model::timeLowerBound(graph, plan, config.sim.timing(), count);
    m.lb_tight_s = warehouse_model::tightTimeLowerBound(graph, plan, config.sim.timing(), count).value();
  }
  m.loading = warehouse_model::loadingSequences(world.deliveries(), final_plan);
  result.report = monitor.report();
  if (monitor.deadlocks() > 0)
  {
    for (const std::string& line : scheduler.describe())
      result.report.push_back("  " + line);
    for (const std::string& line : world.describe())
      result.report.push_back("  " + line);
  }
  if (!result.complete && monitor.deadlocks() == 0 && !lifelong)
    result.report.push_back("stopped at the time limit of " + std::to_string(config.max_time_s) + " s");
  for (const task_scheduler::VehicleReport& report : scheduler.reports(world.now()))
    if (report.broken)
      result.broken.push_back(report.id + ": " + report.fault);
  for (const auto& [mission, where] : planner.book().stranded())
    result.stranded.push_back("mission " + std::to_string(mission) + ": " + where);
  for (const mission_planner::Mission& mission : final_plan.missions)
    if (planner.book().state(mission.id) == mission_planner::MissionState::Undeliverable)
      result.undeliverable.push_back("mission " + std::to_string(mission.id) + " (" + mission.pallet_type + " for " +
                                     mission.truck + "): " + planner.book().reason(mission.id));
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.planning_s = scheduler.planningCosts();
  return result;
}

}  // namespace warehousim
