/// MAPD throughput on pibt2's warehouse map (maps/mapf), beside the published figures: 500 one-pallet tasks at task
/// frequency 10 (ten issued per step), 10 and 50 vehicles, the grid-comparable mode (no turning, lifting or
/// production time) and the physical one, and 50 vehicles with delays (a fifth of them at half speed, a tenth
/// stopped for 20 steps, seeds apart). The grid at 3 m a cell (map_processing movingai.h: the pitch at which each
/// cell and lane of the Table I vehicle is a resource of its own), a step a cell at 0.5 m/s. Prints one line per
/// run; never fails on time or on the figure. `mapd_bench [--seed S] [--tpg-plans-max P] [N...]` runs only the cases
/// numbered N (from 0, in the order below), with the tasks and delays of seed S (default 1), the scheduler's plan
/// budget P.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "pibt2_warehouse.h"
#include "warehousim/batch_run.h"
#include "warehousim/command_line.h"

namespace
{
constexpr double kCell = 3.0;

/// A fifth of the fleet at half speed, a tenth stopped for 20 steps somewhere in the first 200.
std::string randomDelays(std::size_t vehicles, double step_s, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<std::size_t> order(vehicles);
  for (std::size_t v = 0; v < vehicles; ++v)
    order[v] = v + 1;
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> when(0.0, 200.0 * step_s);
  std::ostringstream faults;
  for (std::size_t k = 0; k < vehicles / 5 + vehicles / 10; ++k)
  {
    faults << (k ? "," : "") << "agv_" << order[k] << ":";
    if (k < vehicles / 5)
      faults << "slow=0.5";
    else
      faults << "pause=" << static_cast<int>(when(rng)) << "+" << static_cast<int>(20 * step_s);
  }
  return faults.str();
}

}  // namespace

int main(int argc, char** argv)
{
  const map_processing::LaneGraph graph = warehousim::pibt2Warehouse(kCell);
  struct Case
  {
    std::size_t vehicles;
    bool grid, delays;
    const char* reference;
  };
  const Case cases[] = {{10, true, false, "pibt2 PIBT 0.44"},
                        {50, true, false, "pibt2 PIBT 1.69, TP 1.32"},
                        {50, true, true, "(PIBT and TP keep no guarantee when agents run late)"},
                        {10, false, false, "-"},
                        {50, false, false, "-"}};
  unsigned seed = 1;
  int plans_max = warehousim::RunConfig().scheduler.tpg_plans_max;
  std::vector<int> only;
  for (int a = 1; a < argc; ++a)
    if (std::string(argv[a]) == "--seed" && a + 1 < argc)
      seed = static_cast<unsigned>(std::atoi(argv[++a]));
    else if (std::string(argv[a]) == "--tpg-plans-max" && a + 1 < argc)
      plans_max = std::atoi(argv[++a]);
    else
      only.push_back(std::atoi(argv[a]));
  for (std::size_t index = 0; index < sizeof(cases) / sizeof(cases[0]); ++index)
  {
    const Case& c = cases[index];
    if (!only.empty() && std::find(only.begin(), only.end(), static_cast<int>(index)) == only.end())
      continue;
    warehousim::RunConfig config;
    warehousim::selectSupervisor(config, "tpg");
    config.planner.release = "unordered";
    config.vehicles = c.vehicles;
    config.scheduler.tpg_plans_max = plans_max;
    if (c.grid)
      warehousim::makeGridComparable(config.sim);
    mission_planner::TaskStreamParams tasks;
    tasks.tasks = 500;
    tasks.per_step = 10.0;
    tasks.step_s = kCell / config.sim.speed;
    tasks.seed = seed;
    config.arrivals = mission_planner::generateTaskStream(graph, tasks);
    if (c.delays)
      config.sim.faults = randomDelays(c.vehicles, tasks.step_s, seed);
    const auto start = std::chrono::steady_clock::now();
    const warehousim::RunResult result = warehousim::runBatch(graph, mission_planner::MissionPlan(), config);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
      "warehousim mapd map=pibt2_warehouse cell_m=%.1f vehicles=%zu mode=%s delays=%s %s waiting_pct=%.1f "
      "idle_pct=%.1f deadlocks=%d collisions=%d violations=%d complete=%s wall_s=%.0f reference: %s\n",
      kCell, c.vehicles, c.grid ? "grid-comparable" : "physical", c.delays ? "yes" : "no",
      warehousim::mapdLine(result.metrics, tasks).c_str(), result.metrics.waiting_pct, result.metrics.idle_pct,
      result.metrics.deadlocks, result.metrics.collisions, result.metrics.order_violations,
      result.complete ? "yes" : "no", wall, c.reference);
    std::fflush(stdout);
  }
  return 0;
}
