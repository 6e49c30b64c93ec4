#include "warehousim/command_line.h"

#include <warehouse_model/lifelong_metrics.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace warehousim
{
namespace po = boost::program_options;

namespace
{
/// What the command line sets besides CommandLine's fields.
struct Extra
{
  int vehicles = 0;
  bool dispatch_busy = false;
  std::string cost, release, params_file;
  std::vector<std::string> sets;
};

po::options_description describe(CommandLine& line, Extra& extra)
{
  RunConfig& config = line.config;
  po::options_description options(
    "warehousim --map MAP.mif --orders DIR [--planner NAME] [--supervisor NAME] [--release NAME] [--vehicles N] "
    "[--speed V] [--seed S] [--runs R] [--json OUT] [--cost NAME] [--dispatch-busy 0|1] [--tpg-orders N] "
    "[--tpg-plans-max N] [--tpg-retry S] "
    "[--tpg-slack S] [--tpg-rest 0|1] [--single-lane] [--roadmaps] [--faults SPEC] [--params FILE] "
    "[--set NAME=VALUE]... [--stream PALLETS_PER_HOUR --duration S [--warmup S]]");
  // --vehicles is read as a signed number: a size_t would take "-1" as 18446744073709551615.
  options.add_options()("help,h", "this help")("map", po::value(&line.map), "floorplan")(
    "orders", po::value(&line.orders), "scenario directory")(
    "planner", po::value(&config.planner.method)->default_value(config.planner.method),
    "munkres, munkres_sa, cyclic, max_demand, greedy")(
    "supervisor", po::value(&config.scheduler.supervisor)->default_value(config.scheduler.supervisor),
    "tpg, banker, modified_banker, lookahead")(
    "release", po::value(&extra.release),
    "on_group_done, on_pickup, unordered (default: on_pickup with tpg, unordered with --mapd)")(
    "cost", po::value(&extra.cost), "what a mission costs the planner: distance or time (default: time with tpg)")(
    "dispatch-busy", po::value(&extra.dispatch_busy),
    "give busy vehicles their next mission (default 0: idle ones only, the paper's)")(
    "tpg-orders", po::value(&config.scheduler.tpg_orders)->default_value(config.scheduler.tpg_orders),
    "tpg: priority orders a joint re-plan tries (task_scheduler's ~tpg_orders)")(
    "tpg-plans-max", po::value(&config.scheduler.tpg_plans_max)->default_value(config.scheduler.tpg_plans_max),
    "tpg: most vehicle plans a joint re-plan makes over its orders, 0: no bound (~tpg_plans_max)")(
    "tpg-retry", po::value(&config.scheduler.tpg_retry_s)->default_value(config.scheduler.tpg_retry_s),
    "tpg: where a joint re-plan takes more than ~tpg_retry_above (12) vehicles, a route that could not be planned "
    "is tried again this much later, s (~tpg_retry_s)")(
    "tpg-slack", po::value(&config.scheduler.tpg_slack_s)->default_value(config.scheduler.tpg_slack_s),
    "tpg: how long a new plan may keep a planned visit waiting, s (~tpg_slack_s)")(
    "tpg-rest", po::value(&config.scheduler.tpg_rest_at_work)->default_value(config.scheduler.tpg_rest_at_work),
    "tpg: 1 to stay where the last work was, 0 to go back to the dock (~tpg_rest_at_work)")(
    "vehicles", po::value(&extra.vehicles)->default_value(0), "vehicles (0: one per dock)")(
    "speed", po::value(&config.sim.speed)->default_value(config.sim.speed), "m/s")(
    "seed", po::value(&config.sim.seed)->default_value(config.sim.seed), "first seed")(
    "runs", po::value(&line.runs)->default_value(1), "runs, seeds seed..seed+runs-1; prints their mean")(
    "json", po::value(&line.json), "write every run's figures as JSON")(
    "faults", po::value(&config.sim.faults),
    "vehicles that drive slower or stop a while: agv_2:slow=0.5,agv_3:pause=150+100 (s of virtual time)")(
    "roadmaps", "open areas as lattices of lanes (map_processing's open_area_roadmaps)")(
    "single-lane", "the paper's network: one two-way lane per aisle, however wide, no roadmap in open areas")(
    "vehicle-stats", "print each vehicle's times too")(
    "params", po::value(&extra.params_file),
    "the simulator's parameters from a flat yaml file (config/default.yaml's names), e.g. "
    "config/ode_calibrated.yaml: vehicles that accelerate and slow in bends as the ODE runs do")(
    "set", po::value(&extra.sets)->composing(), "one simulator parameter, after --params: --set accel=0.5")(
    "stream", po::value(&line.stream.pallets_per_hour),
    "lifelong: truck orders arriving at random over the run, this many pallets per hour on average (1-2 stops "
    "of 1-3 pallets, trucks and types from the map; --orders then optional, its orders at the start)")(
    "duration", po::value(&line.stream.duration_s), "lifelong: how long the run lasts, virtual s")(
    "warmup", po::value(&line.warmup_s),
    "lifelong: s left out of the rates at the start (default: a sixth of the run)")(
    "mapd", po::value(&line.mapd.tasks),
    "a MAPD task stream: this many one-pallet tasks from a random loading station to a random truck, --task-rate "
    "per step, run until all are delivered; prints tasks_per_step (--orders then optional)")(
    "task-rate", po::value(&line.mapd.per_step)->default_value(line.mapd.per_step),
    "with --mapd: tasks issued per step (pibt2's task frequency)")(
    "cell", po::value(&line.cell_m)->default_value(line.cell_m),
    "with --mapd: m per grid cell (map_tool --movingai's --cell); a step is a cell at --speed")(
    "grid-comparable", "no turning, lifting or production time, as the MAPF solvers count (with --mapd)");
  return options;
}

}  // namespace

std::string mapdLine(const warehouse_model::RunMetrics& m, const mission_planner::TaskStreamParams& tasks)
{
  const double steps = m.time_s / tasks.step_s;
  char line[200];
  std::snprintf(line, sizeof line, "tasks=%d makespan_s=%.1f steps=%.1f tasks_per_step=%.3f", m.pallets, m.time_s,
                steps, steps > 0.0 ? m.pallets / steps : 0.0);
  return line;
}

std::string usage()
{
  CommandLine line;
  Extra extra;
  std::ostringstream out;
  out << describe(line, extra);
  return out.str();
}

CommandLine parseCommandLine(int argc, const char* const argv[])
{
  CommandLine line;
  Extra extra;
  const po::options_description options = describe(line, extra);
  po::variables_map vm;
  try
  {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
  }
  catch (const po::error& e)
  {
    throw std::invalid_argument(std::string("warehousim: ") + e.what());
  }
  line.help = vm.count("help") > 0;
  line.vehicle_stats = vm.count("vehicle-stats") > 0;
  line.single_lane = vm.count("single-lane") > 0;
  line.roadmaps = vm.count("roadmaps") > 0;
  if (line.single_lane && line.roadmaps)
    throw std::invalid_argument("warehousim: --single-lane and --roadmaps exclude each other");
  if (line.help)
    return line;
  const bool stream = vm.count("stream") > 0, mapd = vm.count("mapd") > 0;
  if (line.map.empty() || (line.orders.empty() && !stream && !mapd))
    throw std::invalid_argument("warehousim: --map and --orders (or --stream, or --mapd) are required");
  if (stream && mapd)
    throw std::invalid_argument("warehousim: --stream and --mapd exclude each other");
  line.grid_comparable = vm.count("grid-comparable") > 0;
  if (!mapd && (!vm["task-rate"].defaulted() || !vm["cell"].defaulted() || line.grid_comparable))
    throw std::invalid_argument("warehousim: --task-rate, --cell and --grid-comparable go with --mapd");
  if (stream != (vm.count("duration") > 0) || (vm.count("warmup") > 0 && !stream))
    throw std::invalid_argument("warehousim: --stream and --duration go together (--warmup with them)");
  if (stream)
  {
    const std::string invalid = line.stream.validate();
    if (!invalid.empty())
      throw std::invalid_argument("warehousim: --stream: " + invalid);
    if (!warehouse_model::settleLifelongWindow(line.stream.duration_s, line.warmup_s).empty())
      throw std::invalid_argument("warehousim: --warmup must be shorter than --duration");
    line.config.duration_s = line.stream.duration_s;
    line.config.warmup_s = line.warmup_s;
    line.config.max_time_s = std::max(line.config.max_time_s, line.stream.duration_s + 1.0);
  }
  if (extra.vehicles < 0)
    throw std::invalid_argument("warehousim: --vehicles must be >= 0 (0: one per dock), not " +
                                std::to_string(extra.vehicles));
  if (line.runs < 1)
    throw std::invalid_argument("warehousim: --runs must be >= 1, not " + std::to_string(line.runs));
  line.config.vehicles = static_cast<std::size_t>(extra.vehicles);
  selectSupervisor(line.config, line.config.scheduler.supervisor);
  if (vm.count("dispatch-busy"))
    line.config.planner.dispatch_busy = extra.dispatch_busy;
  if (vm.count("cost"))
    line.config.planner.cost = extra.cost;
  if (vm.count("release"))
    line.config.planner.release = extra.release;
  else if (mapd)  // MAPD tasks have no loading order: a delivery cell takes what comes
    line.config.planner.release = "unordered";
  // The file, then each --set; --speed and --seed when given win over both.
  SimParams& sim = line.config.sim;
  const double speed = sim.speed;
  const int seed = sim.seed;
  try
  {
    if (!extra.params_file.empty())
      loadParamsFile(extra.params_file, sim);
    for (const std::string& set : extra.sets)
    {
      const std::size_t equals = set.find('=');
      if (equals == std::string::npos)
        throw std::invalid_argument("--set " + set + ": not NAME=VALUE");
      warehouse_params::setField(sim, set.substr(0, equals), set.substr(equals + 1));
    }
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("warehousim: ") + e.what());
  }
  if (!vm["speed"].defaulted())
    sim.speed = speed;
  if (!vm["seed"].defaulted())
    sim.seed = seed;
  if (line.grid_comparable)
    makeGridComparable(sim);
  if (mapd)
  {
    if (!(line.cell_m > 0.0) || !std::isfinite(line.cell_m))
      throw std::invalid_argument("warehousim: --cell must be a positive number of m");
    line.mapd.step_s = line.cell_m / sim.speed;
    const std::string task_invalid = line.mapd.validate();
    if (!task_invalid.empty())
      throw std::invalid_argument("warehousim: --mapd: " + task_invalid);
  }
  const std::string invalid = line.config.sim.validate();
  if (!invalid.empty())
    throw std::invalid_argument("warehousim: --" + invalid);
  // The scheduler's own names (--tpg-orders is its tpg_orders), as its ROS parameters are called.
  const std::string scheduler_invalid = line.config.scheduler.validate();
  if (!scheduler_invalid.empty())
    throw std::invalid_argument("warehousim: scheduler parameter " + scheduler_invalid);
  return line;
}

}  // namespace warehousim
