#pragma once
/// The batch CLI's options (`warehousim --map ... --orders ...`), parsed apart from main so that
/// bad input is tested: every error names the option and what is wrong.
#include <string>

#include "warehousim/batch_run.h"

namespace warehousim
{
struct CommandLine
{
  std::string map;     ///< --map: the floorplan
  std::string orders;  ///< --orders: the scenario directory ("" with --stream: no orders at the start)
  std::string json;    ///< --json: where to write every run's figures, "" for none
  RunConfig config;
  int runs = 1;                ///< --runs: seeds seed..seed+runs-1
  bool vehicle_stats = false;  ///< --vehicle-stats
  bool roadmaps = false;       ///< --roadmaps: open areas as lattices of lanes (GraphParams::open_area_roadmaps)
  bool single_lane = false;    ///< --single-lane: the paper's lane network (GraphParams::useSingleLanes)
  bool help = false;           ///< --help: print usage() and stop
  /// --stream PALLETS_PER_HOUR (with --duration S, --warmup S): a lifelong run on orders generated over time, the
  /// run's seed seeding them too; pallets_per_hour 0: none.
  mission_planner::StreamParams stream{0.0};
  double warmup_s = -1.0;  ///< --warmup; < 0: a sixth of the duration
  /// --mapd TASKS (--task-rate PER_STEP, --cell M): a MAPD task stream (order_stream.h generateTaskStream) run
  /// until every task is delivered; tasks 0: none. step_s is --cell over the speed.
  mission_planner::TaskStreamParams mapd{0};
  double cell_m = 1.5;
  /// --grid-comparable: what the MAPF solvers count and no more: no turning, lifting or production time (the
  /// vehicles still drive, one cell per step at nominal speed, and keep their footprints apart).
  bool grid_comparable = false;
};

/// A MAPD run's throughput as the MAPF literature gives it: "tasks=<delivered> makespan_s=<> steps=<makespan over
/// the step> tasks_per_step=<delivered over steps>".
std::string mapdLine(const warehouse_model::RunMetrics& m, const mission_planner::TaskStreamParams& tasks);

/// The options' description, for --help and errors.
std::string usage();

/// Parses argv (argv[0] is the program). Validates what it can without the files: the options'
/// forms, --vehicles >= 0, --runs >= 1, --map and --orders (or --stream) given, the simulation's parameters, the
/// stream's (--duration given with --stream, a warm-up shorter than the duration).
/// @throws std::invalid_argument naming the option and what is wrong
CommandLine parseCommandLine(int argc, const char* const argv[]);

}  // namespace warehousim
