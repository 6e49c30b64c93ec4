// Decision time of the supervisor per request, for growing fleets on growing grids: every vehicle runs missions
// dock -> station -> dock in a random order of events, and each request() is timed. As real vehicles do, a vehicle
// asks once per stage; if denied it waits to be granted by a re-check (in advance(), timed separately). Under tpg
// each mission is planned in time (TimedPlanner against the plan graph's predictions) and committed: that is timed
// too, per committed leg. One line per fleet size and supervisor:
//   supervisor=modified_banker vehicles=N nodes=M median_us=.. p99_us=..
// followed by a comment line with the counts, the time spent in advance() (which re-checks waiting vehicles) and,
// under tpg, planning per leg. Never fails on time. Usage: supervisor_bench [missions per vehicle, default 2]
#include <map_processing/fleet.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "task_scheduler/motion_model.h"
#include "task_scheduler/supervisor.h"
#include "task_scheduler/timed_planner.h"

namespace
{
using map_processing::LaneGraph;
using map_processing::NodeId;
using map_processing::NodeKind;
using task_scheduler::ResourceModel;
using task_scheduler::Supervisor;
using task_scheduler::Verdict;

constexpr double kVehicleLength = map_processing::kTableIVehicleLength;
constexpr double kVehicleGap = 0.5;
constexpr double kSpacing = 2.0;

struct Grid
{
  LaneGraph graph;
  std::vector<NodeId> docks;
  std::vector<NodeId> stations;
};

/// side x side two-way lanes 2 m apart (one vehicle per lane); docks and stations are leaves 1.4 m into distinct
/// grid cells, so that none is on another's way.
Grid makeGrid(int side, std::size_t docks, std::size_t stations, std::mt19937& rng)
{
  Grid g;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      g.graph.addNode({i * kSpacing, j * kSpacing});
  auto at = [side](int i, int j) { return static_cast<NodeId>(j * side + i); };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
    {
      if (i + 1 < side)
        g.graph.addArc(at(i, j), at(i + 1, j), {}, 1, false);
      if (j + 1 < side)
        g.graph.addArc(at(i, j), at(i, j + 1), {}, 1, false);
    }
  std::vector<NodeId> cells;  // the south-west corners of the cells
  for (int j = 0; j + 1 < side; ++j)
    for (int i = 0; i + 1 < side; ++i)
      cells.push_back(at(i, j));
  std::shuffle(cells.begin(), cells.end(), rng);
  for (std::size_t k = 0; k < docks + stations; ++k)
  {
    const NodeId corner = cells.at(k);
    const auto p = g.graph.node(corner).position;
    const bool dock = k < docks;
    const NodeId leaf = g.graph.addNode({p.x + 0.99, p.y + 0.99}, dock ? NodeKind::Dock : NodeKind::Loading,
                                        (dock ? "Dock-" : "Station-") + std::to_string(k + 1), dock ? "" : "A");
    g.graph.addArc(corner, leaf, {}, 1, false);
    (dock ? g.docks : g.stations).push_back(leaf);
  }
  return g;
}

double percentile(std::vector<double> values, double q)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(k, values.size() - 1)];
}

void run(std::size_t vehicles, int side, const std::string& test, std::size_t missions_per_vehicle)
{
  using Clock = std::chrono::steady_clock;
  std::mt19937 rng(static_cast<std::uint32_t>(vehicles * 7919 + side));
  const Grid grid = makeGrid(side, vehicles, std::max<std::size_t>(4, vehicles / 4), rng);
  const ResourceModel model(grid.graph, kVehicleLength, kVehicleGap);
  task_scheduler::SchedulerParams params;
  params.supervisor = test;
  Supervisor supervisor(model, params);

  std::vector<std::string> ids;
  std::vector<double> request_us, advance_us;
  std::vector<std::size_t> missions_left(vehicles, missions_per_vehicle);
  double now = 0.0;
  const task_scheduler::MotionModel motion(model, nullptr, grid.graph.motion());
  const task_scheduler::TimedPlanner planner(motion, params.tpg_headway_s, params.tpg_slack_s);
  std::vector<double> plan_us;
  std::size_t unplanned = 0;
  // Under tpg: the mission planned in time and committed with its placement; false if it could not be.
  const auto planMission = [&](std::size_t v, NodeId s)
  {
    const auto t0 = Clock::now();
    const task_scheduler::FleetState& state = supervisor.state();
    std::vector<char> avoid(model.resources().size(), 0);
    for (task_scheduler::VehicleIndex u = 0; u < state.vehicleCount(); ++u)
      if (u != v)
        avoid[state.parking(u)] = 1;
    const task_scheduler::PlanGraph& graph = *supervisor.planGraph();
    const auto timed = planner.plan(graph, graph.predict(now), static_cast<task_scheduler::VehicleIndex>(v),
                                    {grid.docks[v], 0.0, now}, {{s, 2.0}, {grid.docks[v], 0.0}}, avoid);
    bool committed = false;
    if (timed)
    {
      const task_scheduler::StagedRoute staged = model.stages(timed->path);
      std::vector<task_scheduler::PlannedStage> planned;
      for (std::size_t i = 1; i < staged.stages.size(); ++i)
        planned.push_back({staged.stages[i], {1.0, 0.5}, timed->enter.at(i - 1), true, timed->after.at(i - 1)});
      committed = supervisor.setRoute(ids[v], timed->path, now, &planned);
    }
    plan_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    unplanned += committed ? 0 : 1;
    return committed;
  };
  for (std::size_t v = 0; v < vehicles; ++v)
  {
    ids.push_back(map_processing::vehicleName(v));
    supervisor.addVehicle(ids.back(), grid.docks[v], now);
  }
  std::uniform_int_distribution<std::size_t> station(0, grid.stations.size() - 1);
  std::size_t grants = 0, denials = 0, stalls = 0;

  std::vector<char> waiting(vehicles, 0);
  std::vector<std::size_t> untried(vehicles);
  auto reset = [&]()
  {
    untried.clear();
    for (std::size_t v = 0; v < vehicles; ++v)
      if (!waiting[v])
        untried.push_back(v);
  };
  reset();
  while (true)
  {
    if (untried.empty())
    {
      bool all_done = true;
      for (std::size_t v = 0; v < vehicles; ++v)
        all_done =
          all_done && missions_left[v] == 0 && supervisor.routeDone(ids[v]) && !supervisor.inTransition(ids[v]);
      if (!all_done)
        ++stalls;  // cannot happen: the supervisor never deadlocks
      break;
    }
    std::uniform_int_distribution<std::size_t> pick(0, untried.size() - 1);
    const std::size_t k = pick(rng);
    const std::size_t v = untried[k];
    const std::string& id = ids[v];
    now += 0.1;
    bool acted = false;
    if (supervisor.inTransition(id))
    {
      const auto t0 = Clock::now();
      supervisor.advance(id, now);
      advance_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      acted = true;
    }
    else if (supervisor.routeDone(id))
    {
      if (missions_left[v] > 0 && test == "tpg")
      {
        if (planMission(v, grid.stations[station(rng)]))
        {
          --missions_left[v];
          acted = true;
        }
      }
      else if (missions_left[v] > 0)
      {
        const NodeId s = grid.stations[station(rng)];
        map_processing::GraphPath path = model.graph().shortestPath(grid.docks[v], s);
        const map_processing::GraphPath back = model.graph().shortestPath(s, grid.docks[v]);
        path.nodes.insert(path.nodes.end(), back.nodes.begin() + 1, back.nodes.end());
        path.arcs.insert(path.arcs.end(), back.arcs.begin(), back.arcs.end());
        if (supervisor.setRoute(id, path, now))
        {
          --missions_left[v];
          acted = true;
        }
      }
    }
    else
    {
      const auto t0 = Clock::now();
      const Verdict verdict = supervisor.request(id, now);
      request_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      acted = verdict == Verdict::Granted;
      (acted ? grants : denials)++;
      waiting[v] = task_scheduler::isWait(verdict) ? 1 : 0;
    }
    bool others = false;
    for (const std::string& granted : supervisor.takeGrants())
    {
      waiting[std::stoul(granted.substr(4)) - 1] = 0;
      ++grants;
      others = true;
    }
    if (acted || others)
      reset();
    else
      untried.erase(untried.begin() + static_cast<std::ptrdiff_t>(k));
  }
  std::printf("supervisor=%s vehicles=%zu nodes=%zu median_us=%.1f p99_us=%.1f\n", test.c_str(), vehicles,
              model.graph().nodes().size(), percentile(request_us, 0.5), percentile(request_us, 0.99));
  std::printf(
    "#   grid=%dx%d resources=%zu requests=%zu grants=%zu denials=%zu stalls=%zu advance_median_us=%.1f "
    "advance_p99_us=%.1f\n",
    side, side, model.resources().size(), request_us.size(), grants, denials, stalls, percentile(advance_us, 0.5),
    percentile(advance_us, 0.99));
  if (test == "tpg")
    std::printf("#   tpg planning per committed leg: legs=%zu median_us=%.1f p99_us=%.1f refused=%zu\n", plan_us.size(),
                percentile(plan_us, 0.5), percentile(plan_us, 0.99), unplanned);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv)
{
  const std::size_t missions = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 2;
  const std::pair<std::size_t, int> sizes[] = {{4, 10}, {16, 20}, {64, 30}, {256, 40}};
  for (const auto& [vehicles, side] : sizes)
    for (const char* test : {"banker", "modified_banker", "tpg"})
      run(vehicles, side, test, vehicles > 64 ? 1 : missions);  // 256 vehicles: one mission each keeps it minutes
  return 0;
}
