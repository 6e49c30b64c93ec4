// MAPD task streams on grids imported from MovingAI maps (map_processing movingai.h): every task delivered, the run
// lasting until the last one is, safe in both modes (the physical one and the grid-comparable one).
#include <gtest/gtest.h>
#include <map_processing/movingai.h>

#include "batch_fixtures.h"

namespace warehousim
{
namespace
{
/// A 12 x 7 grid with two shelves, its marks the default (shelf faces are task cells, the outer columns rest), at
/// 3 m a cell: each cell and lane a resource of its own.
const map_processing::LaneGraph& smallGrid()
{
  static const map_processing::LaneGraph graph = []
  {
    const map_processing::GridMap map = map_processing::readMovingAiMap(
      "height 7\nwidth 12\nmap\n"
      "............\n"
      "............\n"
      "...TTTTTT...\n"
      "............\n"
      "...TTTTTT...\n"
      "............\n"
      "............\n",
      "small.map");
    const map_processing::GridFloorplan plan =
      map_processing::gridFloorplan(map, map_processing::defaultTaskMarks(map), 3.0);
    return map_processing::buildLaneGraph(map_processing::toFloorplan(plan, "small"), map_processing::GraphParams());
  }();
  return graph;
}

RunResult runTasks(int tasks, double per_step, bool grid_comparable, std::size_t vehicles,
                   const std::string& release = "unordered")
{
  RunConfig config;
  selectSupervisor(config, "tpg");
  config.planner.release = release;  // warehousim --mapd's default: MAPD tasks have no loading order
  config.vehicles = vehicles;
  if (grid_comparable)
    makeGridComparable(config.sim);
  mission_planner::TaskStreamParams stream;
  stream.tasks = tasks;
  stream.per_step = per_step;
  stream.step_s = 3.0 / config.sim.speed;
  config.arrivals = mission_planner::generateTaskStream(smallGrid(), stream);
  return runBatch(smallGrid(), mission_planner::MissionPlan(), config);
}

TEST(MapdTest, EveryTaskIsDeliveredInBothModes)
{
  for (const bool grid : {false, true})
  {
    SCOPED_TRACE(grid ? "grid-comparable" : "physical");
    const RunResult result = runTasks(40, 2.0, grid, 6);
    expectNothingAmiss(result);
    EXPECT_TRUE(result.complete);
    EXPECT_EQ(result.metrics.pallets, 40);
    EXPECT_FALSE(result.lifelong);  // a MAPD run has a makespan, not a window
  }
}

TEST(MapdTest, TasksThatComeLateAreWaitedFor)
{
  // One task every 20 steps: the fleet is idle (every task so far done) long before the next comes. The run must
  // not end there, nor count the quiet as a deadlock.
  const RunResult result = runTasks(4, 0.05, true, 3);
  expectNothingAmiss(result);
  EXPECT_EQ(result.metrics.pallets, 4);
  EXPECT_GT(result.metrics.time_s, 3 * 20 * 6.0);  // the last is issued at step 60, 6 s a step
}

TEST(MapdTest, WithoutALoadingOrderTheTasksToOneCellDoNotWaitForEachOther)
{
  // Many tasks per delivery cell (a 12 x 7 grid has few): in the trucks' loading order each waits until the one
  // before it is picked; unordered, the cell takes them as they come. Both safe, the second sooner.
  const RunResult ordered = runTasks(40, 4.0, true, 6, "on_pickup"), unordered = runTasks(40, 4.0, true, 6);
  expectNothingAmiss(ordered);
  expectNothingAmiss(unordered);
  EXPECT_EQ(unordered.metrics.pallets, 40);
  EXPECT_LT(unordered.metrics.time_s, ordered.metrics.time_s);
}

TEST(MapdTest, TheGridComparableModeIsFaster)
{
  const RunResult physical = runTasks(30, 5.0, false, 6), grid = runTasks(30, 5.0, true, 6);
  EXPECT_LT(grid.metrics.time_s, physical.metrics.time_s);  // no turning, lifting or waiting for production
}

}  // namespace
}  // namespace warehousim
