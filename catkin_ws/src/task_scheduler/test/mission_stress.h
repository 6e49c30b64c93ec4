#pragma once
// Randomised mission sets run through the Supervisor as the task scheduler would drive it (paper Section VI):
// a mission's route is dock -> loading station -> dock; at the station (pallet picked) the vehicle is rerouted
// station -> truck -> dock, trying the k shortest paths; if none is safe it carries on toward its dock and tries
// again at every step. Vehicles act in a random order; a vehicle that cannot act is skipped. If nobody can act
// before every mission is done, that is a deadlock. Optionally vehicles go offline for a while (faults). Under
// "tpg+rests" a vehicle stays at the truck it delivered to, where that is a free dead end (the task scheduler's
// tpg_rest_at_work), and one resting where another must go is sent home first.
// Shared by test/stress_test.cpp and bench/supervisor_stress.cpp.
#include <map_processing/fleet.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "task_scheduler/invariants.h"
#include "task_scheduler/motion_model.h"
#include "task_scheduler/request_decision.h"
#include "task_scheduler/supervisor.h"
#include "task_scheduler/timed_planner.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace testing
{
struct Mission
{
  map_processing::NodeId input = map_processing::kNoNode;
  map_processing::NodeId output = map_processing::kNoNode;
};

/// Totals over mission sets.
struct StressStats
{
  std::size_t mission_sets = 0;
  std::size_t missions = 0;
  std::size_t vehicles = 0;
  std::size_t events = 0;
  std::size_t grants = 0;
  std::size_t denials = 0;
  std::size_t routes_refused = 0;  ///< setRoute calls refused as unsafe (each alternative counted)
  std::size_t faults = 0;          ///< vehicles taken offline
  std::size_t rests = 0;           ///< routes ending at the truck (tpg+rests)
  std::size_t moved_on = 0;        ///< resting vehicles sent home because another had to go there
  std::size_t deadlocks = 0;
  std::size_t invariant_breaks = 0;
  std::size_t longest_denial_run = 0;  ///< most consecutive denied requests of one vehicle
  std::size_t audits = 0;              ///< events after which every waiting vehicle was checked anew
  std::size_t missed_grants = 0;       ///< waiting vehicles found grantable with nobody left to re-check them
  std::string first_failure;
};

/// A fleet layout: graph resources, docks (one per vehicle, in order) and the stations missions go between.
struct StressLayout
{
  const ResourceModel* model = nullptr;
  std::vector<map_processing::NodeId> docks;
  std::vector<map_processing::NodeId> inputs;
  std::vector<map_processing::NodeId> outputs;
};

class MissionRun
{
public:
  MissionRun(const StressLayout& layout, std::size_t vehicles, const std::string& test, bool faults, std::mt19937& rng,
             std::size_t missions_per_vehicle)
    : layout_(layout),
      supervisor_(*layout.model, params(test)),
      rests_(test == "tpg+rests"),
      motion_(*layout.model, nullptr, layout.model->graph().motion()),
      planner_(motion_, 0.5, 3.0),
      faults_(faults),
      rng_(rng)
  {
    std::uniform_int_distribution<std::size_t> in(0, layout.inputs.size() - 1), out(0, layout.outputs.size() - 1);
    std::uniform_int_distribution<std::size_t> count(1, missions_per_vehicle);
    for (std::size_t v = 0; v < vehicles; ++v)
    {
      Agent a;
      a.id = map_processing::vehicleName(v);
      a.dock = layout.docks[v];
      const std::size_t n = count(rng_);
      for (std::size_t m = 0; m < n; ++m)
        a.missions.push_back({layout.inputs[in(rng_)], layout.outputs[out(rng_)]});
      supervisor_.addVehicle(a.id, a.dock, now_);
      agents_.push_back(a);
    }
  }

  /// With audit, after every event at which no vehicle is in transition (so that no advance() will re-check the
  /// waiting vehicles), every waiting vehicle is decided anew on a copy of the state: none may be grantable.
  void setAudit(bool audit) { audit_ = audit; }

  /// Runs to the end; false on a deadlock or a broken invariant (stats.first_failure says which).
  bool run(StressStats& stats, std::size_t max_events = 2000000)
  {
    ++stats.mission_sets;
    stats.vehicles += agents_.size();
    for (const Agent& a : agents_)
      stats.missions += a.missions.size();
    std::vector<std::size_t> untried;
    auto resetUntried = [&]()
    {
      untried.clear();
      for (std::size_t i = 0; i < agents_.size(); ++i)
        if (!agents_[i].offline)
          untried.push_back(i);
    };
    resetUntried();
    std::bernoulli_distribution fault(faults_ ? 0.01 : 0.0);
    for (std::size_t event = 0; event < max_events; ++event)
    {
      if (allDone())
        return true;
      for (Agent& a : agents_)
        if (a.offline && --a.offline_events == 0)
        {
          setOnline(a, true, stats);
          resetUntried();
        }
      if (fault(rng_))
        takeOffline(stats);
      if (untried.empty())
      {
        // Nobody online can act. Only a fault may explain it: bring a vehicle back.
        auto off = std::find_if(agents_.begin(), agents_.end(), [](const Agent& a) { return a.offline; });
        if (off == agents_.end())
          return fail(stats, "deadlock: no vehicle can move", true);
        setOnline(*off, true, stats);
        resetUntried();
        continue;
      }
      std::uniform_int_distribution<std::size_t> pick(0, untried.size() - 1);
      const std::size_t k = pick(rng_);
      Agent& a = agents_[untried[k]];
      now_ += 0.25;
      ++stats.events;
      const bool acted = act(a, stats);
      const bool others = !supervisor_.takeGrants().empty();
      const auto violations = supervisor_.invariantViolations();
      if (!violations.empty())
      {
        ++stats.invariant_breaks;
        return fail(stats, "invariant: " + violations.front(), false);
      }
      if (audit_ && !auditWaiting(stats))
        return fail(stats, "a waiting vehicle could be granted but nobody will re-check it", false);
      if (acted || others)
        resetUntried();
      else
        untried.erase(untried.begin() + static_cast<std::ptrdiff_t>(k));
    }
    return fail(stats, "event limit reached", true);
  }

  const Supervisor& supervisor() const { return supervisor_; }

private:
  bool auditWaiting(StressStats& stats)
  {
    const FleetState& state = supervisor_.state();
    for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
      if (state.inTransition(v))
        return true;
    ++stats.audits;
    FleetState copy = state;
    const PlanGraph* order = supervisor_.planGraph();
    const auto test = order ? nullptr : makeSafetyTest(supervisor_.safetyTestName());
    for (const std::string& id : supervisor_.waiting())
    {
      const VehicleIndex v = supervisor_.index(id);
      const bool grantable = order
                               ? state.physicalCheck(v) == Verdict::Granted && order->orderCheck(v) == Verdict::Granted
                               : decideRequest(copy, test.get(), v) == Verdict::Granted;
      if (grantable)
      {
        ++stats.missed_grants;
        return false;
      }
    }
    return true;
  }

  enum class Phase
  {
    Home,     ///< no mission: at or on its way to its dock
    ToInput,  ///< on its way to the loading station
    ToOutput  ///< loaded, on its way to the truck
  };
  struct Agent
  {
    std::string id;
    map_processing::NodeId dock = map_processing::kNoNode;
    std::deque<Mission> missions;
    Phase phase = Phase::Home;
    bool leg_pending = false;  ///< picked, still without a route to the truck
    std::size_t target_stage = static_cast<std::size_t>(-1);
    bool offline = false;
    std::size_t offline_events = 0;
    std::size_t denial_run = 0;
  };

  static SchedulerParams params(const std::string& test)
  {
    SchedulerParams p;
    p.supervisor = test == "tpg+rests" ? "tpg" : test;
    return p;
  }

  /// Whether the vehicle may stay at the truck once it has delivered there: a free dead end.
  bool mayRestAt(const Agent& a, map_processing::NodeId truck) const
  {
    const ResourceModel& model = *layout_.model;
    const ResourceId r = model.nodeResource(truck);
    return rests_ && model.graph().deadEndStation(truck) && model.resource(r).nodes.size() == 1 &&
           supervisor_.mayRest(supervisor_.index(a.id), {Stage{r, Direction::None}}) &&
           supervisor_.state().mayRestAt(supervisor_.index(a.id), r);
  }

  /// Sends home any idle vehicle resting at the node a is to go to.
  void moveOn(const Agent& a, map_processing::NodeId via, StressStats& stats)
  {
    const ResourceId r = layout_.model->nodeResource(via);
    for (const Agent& u : agents_)
    {
      const VehicleIndex v = supervisor_.index(u.id);
      if (&u == &a || u.offline || u.phase != Phase::Home || !supervisor_.routeDone(u.id) ||
          supervisor_.state().parking(v) != r || r == supervisor_.state().home(v))
        continue;
      if (supervisor_.setRoute(u.id, layout_.model->graph().shortestPath(supervisor_.position(u.id), u.dock), now_))
        ++stats.moved_on;
    }
  }

  bool allDone() const
  {
    for (const Agent& a : agents_)
      if (!a.missions.empty() || a.phase != Phase::Home || a.offline || !supervisor_.routeDone(a.id) ||
          supervisor_.inTransition(a.id))
        return false;
    return true;
  }

  bool fail(StressStats& stats, const std::string& what, bool deadlock)
  {
    if (deadlock)
      ++stats.deadlocks;
    if (stats.first_failure.empty())
      stats.first_failure =
        what + " (" + supervisor_.safetyTestName() + ", set " + std::to_string(stats.mission_sets) + ")";
    return false;
  }

  /// Under tpg: the route planned in time via the station to the dock (or, resting, no further), placed among the
  /// others' plans.
  bool planRoute(Agent& a, map_processing::NodeId via, bool rest, StressStats& stats)
  {
    const VehicleIndex v = supervisor_.index(a.id);
    const FleetState& state = supervisor_.state();
    std::vector<char> avoid(layout_.model->resources().size(), 0);
    for (VehicleIndex u = 0; u < state.vehicleCount(); ++u)
      if (u != v)
        avoid[state.parking(u)] = 1;
    const PlanGraph& graph = *supervisor_.planGraph();
    const std::optional<TimedRoute> timed =
      planner_.plan(graph, graph.predict(now_), v, {supervisor_.position(a.id), 0.0, now_},
                    {{via, 1.0}, {rest ? via : a.dock, 0.0}}, avoid);
    if (!timed)
      return false;
    const StagedRoute staged = layout_.model->stages(timed->path);
    std::vector<PlannedStage> planned;
    for (std::size_t i = 1; i < staged.stages.size(); ++i)
      planned.push_back({staged.stages[i], {1.0, 0.5}, timed->enter.at(i - 1), true, timed->after.at(i - 1)});
    if (!supervisor_.setRoute(a.id, timed->path, now_, &planned))
    {
      ++stats.routes_refused;
      return false;
    }
    const std::size_t offset = state.route(v).size() - staged.stages.size();
    for (std::size_t i = 0; i < staged.exits.size(); ++i)
      if (staged.exits[i] == via)
      {
        a.target_stage = offset + i;
        break;
      }
    return true;
  }

  /// Tries routes from where the vehicle is, via the station, to its dock (or resting at the truck): the k shortest
  /// first legs.
  bool tryRoute(Agent& a, map_processing::NodeId via, StressStats& stats)
  {
    if (rests_)
      moveOn(a, via, stats);
    const bool rest = a.phase == Phase::ToOutput && mayRestAt(a, via);
    stats.rests += rest ? 1 : 0;
    // Planned in time from a node stage (as the task scheduler plans), mostly; else placed after everything.
    const bool at_node = !layout_.model->isArc(supervisor_.state().currentStage(supervisor_.index(a.id)).resource);
    if (supervisor_.planGraph() != nullptr && at_node && rng_() % 4 != 0 && planRoute(a, via, rest, stats))
      return true;
    const auto& graph = layout_.model->graph();
    const map_processing::NodeId from = supervisor_.position(a.id);
    map_processing::GraphPath back = graph.shortestPath(via, a.dock);
    if (rest)
      back = map_processing::GraphPath{{}, {via}, 0.0};
    for (const map_processing::GraphPath& leg : graph.kShortestPaths(from, via, 3))
    {
      map_processing::GraphPath path = leg;
      path.nodes.insert(path.nodes.end(), back.nodes.begin() + 1, back.nodes.end());
      path.arcs.insert(path.arcs.end(), back.arcs.begin(), back.arcs.end());
      if (supervisor_.setRoute(a.id, path, now_))
      {
        const std::size_t full = layout_.model->stages(path).stages.size();
        const std::size_t offset = supervisor_.state().route(supervisor_.index(a.id)).size() - full;
        a.target_stage = offset + layout_.model->stages(leg).stages.size() - 1;
        return true;
      }
      ++stats.routes_refused;
    }
    return false;
  }

  bool atTarget(const Agent& a) const
  {
    const VehicleIndex v = supervisor_.index(a.id);
    return supervisor_.state().stageIndex(v) == a.target_stage && !supervisor_.inTransition(a.id);
  }

  /// One step of one vehicle; whether anything changed.
  bool act(Agent& a, StressStats& stats)
  {
    if (supervisor_.inTransition(a.id))
    {
      supervisor_.advance(a.id, now_);
      return true;
    }
    if (a.phase == Phase::ToInput && atTarget(a))
    {
      a.phase = Phase::ToOutput;  // picked
      a.leg_pending = true;
      a.target_stage = static_cast<std::size_t>(-1);
      return true;
    }
    if (a.phase == Phase::ToOutput && !a.leg_pending && atTarget(a))
    {
      a.phase = Phase::Home;  // dropped; the route goes on to the dock
      a.missions.pop_front();
      a.target_stage = static_cast<std::size_t>(-1);
      return true;
    }
    if (a.leg_pending && tryRoute(a, a.missions.front().output, stats))
    {
      a.leg_pending = false;
      return true;
    }
    if (a.phase == Phase::Home && !a.missions.empty() && supervisor_.routeDone(a.id))
    {
      if (tryRoute(a, a.missions.front().input, stats))
      {
        a.phase = Phase::ToInput;
        return true;
      }
      return false;
    }
    if (supervisor_.routeDone(a.id))
      return false;
    const Verdict verdict = supervisor_.request(a.id, now_);
    if (verdict == Verdict::Granted)
    {
      ++stats.grants;
      a.denial_run = 0;
      return true;
    }
    ++stats.denials;
    stats.longest_denial_run = std::max(stats.longest_denial_run, ++a.denial_run);
    return false;
  }

  void takeOffline(StressStats& stats)
  {
    std::uniform_int_distribution<std::size_t> pick(0, agents_.size() - 1);
    Agent& a = agents_[pick(rng_)];
    if (a.offline || std::any_of(agents_.begin(), agents_.end(), [](const Agent& x) { return x.offline; }))
      return;
    std::uniform_int_distribution<std::size_t> length(10, 200);
    a.offline = true;
    a.offline_events = length(rng_);
    supervisor_.setOnline(a.id, false, now_);
    ++stats.faults;
  }

  void setOnline(Agent& a, bool online, StressStats& /*stats*/)
  {
    a.offline = !online;
    a.offline_events = 0;
    supervisor_.setOnline(a.id, online, now_);
  }

  const StressLayout& layout_;
  Supervisor supervisor_;
  bool rests_;
  MotionModel motion_;
  TimedPlanner planner_;
  bool faults_;
  bool audit_ = false;
  std::mt19937& rng_;
  std::vector<Agent> agents_;
  double now_ = 0.0;
};

/// The supervisors the stress sets take turns with (tpg+rests: tpg, vehicles resting at the trucks).
constexpr const char* kStressTests[] = {"banker", "modified_banker", "tpg", "tpg+rests"};
constexpr std::size_t kStressTestCount = sizeof(kStressTests) / sizeof(kStressTests[0]);

/// Runs sets mission sets on one layout with its docks' vehicles (at most vehicles of them), the supervisors taking
/// turns; faults (a vehicle offline for a while) in about one set in ten.
inline void runLayoutSets(const StressLayout& layout, std::size_t vehicles, std::size_t sets, std::uint32_t seed,
                          StressStats& stats)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> fleet(std::min<std::size_t>(2, vehicles), vehicles);
  std::bernoulli_distribution faults(0.1);
  for (std::size_t i = 0; i < sets; ++i)
  {
    MissionRun run(layout, fleet(rng), kStressTests[i % kStressTestCount], faults(rng), rng, 3);
    run.setAudit(i % 20 < 2);
    run.run(stats);
  }
}

/// Runs sets mission sets, each on a freshly generated layout: grids (4-7 x 4-6, some with squeezed columns that
/// make clusters) and rings (8-14 nodes, one-way or two-way), with 4-8 vehicles and 2-6 stations.
inline void runGeneratedSets(std::size_t sets, std::uint32_t seed, StressStats& stats)
{
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < sets; ++i)
  {
    std::uniform_int_distribution<int> vehicles(4, 8), stations(2, 6);
    const int n = vehicles(rng);
    const int st = stations(rng);
    Layout layout;
    if (i % 3 == 2)
    {
      std::uniform_int_distribution<int> size(8, 14);
      const int ring = std::max(size(rng), std::max(n, st));
      layout = ringLayout(ring, 3.0, rng() % 2 == 0, n, st);
    }
    else
    {
      std::uniform_int_distribution<int> cols(4, 7), rows(4, 6);
      const bool squeeze = rng() % 2 == 0;
      int c = cols(rng), r = rows(rng);
      while ((squeeze ? 2 * r : 2 * (r + c) - 4) < n)
        ++r;
      layout = gridLayout(c, r, 2.0, n, std::min(st, (c - 2) * (r - 2)), rng, squeeze);
    }
    const ResourceModel model(layout.graph, kVehicleLength, kVehicleGap);
    StressLayout stress;
    stress.model = &model;
    stress.docks = layout.docks;
    const std::size_t half = std::max<std::size_t>(1, layout.stations.size() / 2);
    stress.inputs.assign(layout.stations.begin(), layout.stations.begin() + static_cast<std::ptrdiff_t>(half));
    stress.outputs.assign(layout.stations.begin() + static_cast<std::ptrdiff_t>(half), layout.stations.end());
    if (stress.outputs.empty())
      stress.outputs = stress.inputs;
    std::bernoulli_distribution faults(0.1);
    MissionRun run(stress, layout.docks.size(), kStressTests[i % kStressTestCount], faults(rng), rng, 3);
    run.setAudit(i % 20 < 2);
    run.run(stats);
  }
}

/// One line of totals.
inline std::string summary(const std::string& name, const StressStats& s)
{
  char line[512];
  std::snprintf(line, sizeof(line),
                "[stress] %s mission_sets=%zu vehicles=%zu missions=%zu events=%zu grants=%zu denials=%zu "
                "routes_refused=%zu faults=%zu rests=%zu moved_on=%zu deadlocks=%zu invariant_breaks=%zu "
                "longest_denial_run=%zu audits=%zu missed_grants=%zu",
                name.c_str(), s.mission_sets, s.vehicles, s.missions, s.events, s.grants, s.denials, s.routes_refused,
                s.faults, s.rests, s.moved_on, s.deadlocks, s.invariant_breaks, s.longest_denial_run, s.audits,
                s.missed_grants);
  return line;
}

}  // namespace testing
}  // namespace task_scheduler
