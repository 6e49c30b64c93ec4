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
};

/// The options' description, for --help and errors.
std::string usage();

/// Parses argv (argv[0] is the program). Validates what it can without the files: the options'
/// forms, --vehicles >= 0, --runs >= 1, --map and --orders (or --stream) given, the simulation's parameters, the
/// stream's (--duration given with --stream, a warm-up shorter than the duration).
/// @throws std::invalid_argument naming the option and what is wrong
CommandLine parseCommandLine(int argc, const char* const argv[]);

}  // namespace warehousim
