/// Batch runs per second: the whole S1 (planner, scheduler, simulated fleet, monitor) in one
/// process, for each safety test. Prints one line each; never fails on time.
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <chrono>
#include <cstdio>

#include "warehousim/batch_run.h"

#ifndef WAREHOUSIM_MAPS
#define WAREHOUSIM_MAPS "maps"
#endif
#ifndef WAREHOUSIM_ORDERS
#define WAREHOUSIM_ORDERS "orders"
#endif

int main()
{
  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(WAREHOUSIM_MAPS "/vmac2011.mif"), map_processing::GraphParams());
  const mission_planner::MissionPlan plan =
    mission_planner::makeMissions(mission_planner::readScenario(WAREHOUSIM_ORDERS "/s1"));
  for (const char* supervisor : {"tpg", "banker", "modified_banker", "lookahead"})
  {
    warehousim::RunConfig config;
    warehousim::selectSupervisor(config, supervisor);
    const int runs = 20;
    double simulated = 0.0;
    bool clean = true;
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < runs; ++r)
    {
      config.sim.seed = r + 1;
      const warehousim::RunResult result = warehousim::runBatch(graph, plan, config);
      simulated += result.metrics.time_s;
      clean = clean && result.complete && result.report.empty();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
      "warehousim batch scenario=s1 supervisor=%s runs=%d runs_per_s=%.1f ms_per_run=%.1f "
      "simulated_s_per_wall_s=%.0f all_clean=%s\n",
      supervisor, runs, runs / wall, 1000.0 * wall / runs, simulated / wall, clean ? "yes" : "no");
  }
  return 0;
}
