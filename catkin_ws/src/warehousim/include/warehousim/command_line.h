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
  std::string orders;  ///< --orders: the scenario directory
  std::string json;    ///< --json: where to write every run's figures, "" for none
  RunConfig config;
  int runs = 1;                ///< --runs: seeds seed..seed+runs-1
  bool vehicle_stats = false;  ///< --vehicle-stats
  bool roadmaps = false;       ///< --roadmaps: open areas as lattices of lanes (GraphParams::open_area_roadmaps)
  bool single_lane = false;    ///< --single-lane: the paper's lane network (GraphParams::useSingleLanes)
  bool help = false;           ///< --help: print usage() and stop
};

/// The options' description, for --help and errors.
std::string usage();

/// Parses argv (argv[0] is the program). Validates what it can without the files: the options'
/// forms, --vehicles >= 0, --runs >= 1, --map and --orders given, the simulation's parameters.
/// @throws std::invalid_argument naming the option and what is wrong
CommandLine parseCommandLine(int argc, const char* const argv[]);

}  // namespace warehousim
