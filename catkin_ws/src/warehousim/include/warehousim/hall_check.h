#pragma once
/// The properties every hall must have, checked on one floorplan and its orders: the lane graph builds, is
/// connected, reaches every station from every dock and back, keeps the footprint's clearance from walls
/// and obstacles; its well-formedness is reported (lanes and resources); and batch runs of its orders
/// deliver every pallet in loading order without deadlock or collision, for every supervisor and number of
/// vehicles asked. The generated-hall suite (test/hall_suite_test.cpp) and bench (bench/hall_bench.cpp) run
/// it over maps/generate.py's halls.
#include <cstddef>
#include <string>
#include <vector>

#include "warehousim/batch_run.h"

namespace warehousim
{
struct HallCheckOptions
{
  /// Safety tests to run every vehicle count with (task_scheduler's supervisor names).
  std::vector<std::string> supervisors{"tpg", "banker", "modified_banker", "lookahead"};
  /// Vehicle counts to run, each capped at the docks; empty: 1, 2, half and one per dock.
  std::vector<std::size_t> vehicles;
  int seed = 1;  ///< simulator seed of every run
  /// m: the load the vehicles carry (lanes, scheduler and simulator alike); 0 = none.
  double load_length = 0.0;
  double load_width = 0.0;
};

/// One batch run of the check.
struct HallRun
{
  std::string supervisor;
  std::size_t vehicles = 0;
  bool ok = false;  ///< complete, in loading order, no deadlock, collision or loss; no exception
  warehouse_model::RunMetrics metrics;
  std::string problem;  ///< why not ok, with the run's report
};

struct HallCheck
{
  bool built = false;  ///< map and orders read, lane graph built
  std::size_t docks = 0;
  std::vector<std::string> problems;  ///< every property that failed, in words (empty: all hold)
  std::string well_formed;            ///< the lane graph's "well_formed=..." line
  std::string resources_well_formed;  ///< the same for the scheduler's resources
  std::vector<std::string> notes;     ///< endpoints that share a resource, and why
  std::vector<HallRun> runs;
  bool delivered() const;  ///< built and every run ok
};

/// Checks the hall MIF (with its MID) against the orders in orders_dir. Never throws on a bad hall: what is
/// wrong is in problems.
HallCheck checkHall(const std::string& mif, const std::string& orders_dir, const HallCheckOptions& options);

}  // namespace warehousim
