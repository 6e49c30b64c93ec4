#include "warehousim/command_line.h"

#include <boost/program_options.hpp>
#include <sstream>
#include <stdexcept>

namespace warehousim
{
namespace po = boost::program_options;

namespace
{
po::options_description describe(CommandLine& line, int& vehicles, bool& dispatch_busy, std::string& cost,
                                 std::string& release)
{
  RunConfig& config = line.config;
  po::options_description options(
    "warehousim --map MAP.mif --orders DIR [--planner NAME] [--supervisor NAME] [--release NAME] [--vehicles N] "
    "[--speed V] [--seed S] [--runs R] [--json OUT] [--cost NAME] [--dispatch-busy 0|1] [--tpg-orders N] "
    "[--tpg-slack S] [--tpg-rest 0|1] [--single-lane] [--roadmaps] [--faults SPEC]");
  // --vehicles is read as a signed number: a size_t would take "-1" as 18446744073709551615.
  options.add_options()("help,h", "this help")("map", po::value(&line.map), "floorplan")(
    "orders", po::value(&line.orders), "scenario directory")(
    "planner", po::value(&config.planner.method)->default_value(config.planner.method),
    "munkres, munkres_sa, cyclic, max_demand, greedy")(
    "supervisor", po::value(&config.scheduler.supervisor)->default_value(config.scheduler.supervisor),
    "tpg, banker, modified_banker, lookahead")("release", po::value(&release),
                                               "on_group_done, on_pickup (default: on_pickup with tpg)")(
    "cost", po::value(&cost), "what a mission costs the planner: distance or time (default: time with tpg)")(
    "dispatch-busy", po::value(&dispatch_busy),
    "give busy vehicles their next mission (default 0: idle ones only, the paper's)")(
    "tpg-orders", po::value(&config.scheduler.tpg_orders)->default_value(config.scheduler.tpg_orders),
    "tpg: priority orders a joint re-plan tries (task_scheduler's ~tpg_orders)")(
    "tpg-slack", po::value(&config.scheduler.tpg_slack_s)->default_value(config.scheduler.tpg_slack_s),
    "tpg: how long a new plan may keep a planned visit waiting, s (~tpg_slack_s)")(
    "tpg-rest", po::value(&config.scheduler.tpg_rest_at_work)->default_value(config.scheduler.tpg_rest_at_work),
    "tpg: 1 to stay where the last work was, 0 to go back to the dock (~tpg_rest_at_work)")(
    "vehicles", po::value(&vehicles)->default_value(0), "vehicles (0: one per dock)")(
    "speed", po::value(&config.sim.speed)->default_value(config.sim.speed), "m/s")(
    "seed", po::value(&config.sim.seed)->default_value(config.sim.seed), "first seed")(
    "runs", po::value(&line.runs)->default_value(1), "runs, seeds seed..seed+runs-1; prints their mean")(
    "json", po::value(&line.json), "write every run's figures as JSON")(
    "faults", po::value(&config.sim.faults),
    "vehicles that drive slower or stop a while: agv_2:slow=0.5,agv_3:pause=150+100 (s of virtual time)")(
    "roadmaps", "open areas as lattices of lanes (map_processing's open_area_roadmaps)")(
    "single-lane", "the paper's network: one two-way lane per aisle, however wide, no roadmap in open areas")(
    "vehicle-stats", "print each vehicle's times too");
  return options;
}

}  // namespace

std::string usage()
{
  CommandLine line;
  int vehicles = 0;
  bool dispatch_busy = false;
  std::string cost, release;
  std::ostringstream out;
  out << describe(line, vehicles, dispatch_busy, cost, release);
  return out.str();
}

CommandLine parseCommandLine(int argc, const char* const argv[])
{
  CommandLine line;
  int vehicles = 0;
  bool dispatch_busy = false;
  std::string cost, release;
  const po::options_description options = describe(line, vehicles, dispatch_busy, cost, release);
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
  if (line.map.empty() || line.orders.empty())
    throw std::invalid_argument("warehousim: --map and --orders are required");
  if (vehicles < 0)
    throw std::invalid_argument("warehousim: --vehicles must be >= 0 (0: one per dock), not " +
                                std::to_string(vehicles));
  if (line.runs < 1)
    throw std::invalid_argument("warehousim: --runs must be >= 1, not " + std::to_string(line.runs));
  line.config.vehicles = static_cast<std::size_t>(vehicles);
  selectSupervisor(line.config, line.config.scheduler.supervisor);
  if (vm.count("dispatch-busy"))
    line.config.planner.dispatch_busy = dispatch_busy;
  if (vm.count("cost"))
    line.config.planner.cost = cost;
  if (vm.count("release"))
    line.config.planner.release = release;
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
