// warehousim: batch runs of the whole warehouse in one process (see the package README).
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>
#include <mission_planner/mission.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "warehousim/batch_run.h"
#include "warehousim/command_line.h"

using namespace warehousim;

namespace
{
void writeJson(const std::string& path, const std::vector<RunResult>& runs)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot open for writing");
  out.precision(12);  // full figures: a comparison with another run must not depend on rounding
  out << "[\n";
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    const warehouse_model::RunMetrics& m = runs[r].metrics;
    out << "  {\"distance_m\": " << m.distance_m << ", \"time_s\": " << m.time_s << ", \"pallets\": " << m.pallets
        << ", \"idle_pct\": " << m.idle_pct << ", \"waiting_pct\": " << m.waiting_pct
        << ", \"deadlocks\": " << m.deadlocks << ", \"collisions\": " << m.collisions
        << ", \"order_violations\": " << m.order_violations << ", \"lost_or_duplicated\": " << m.lost_or_duplicated
        << ", \"lb_s\": " << m.lb_s << ", \"lb_tight_s\": " << m.lb_tight_s
        << ", \"complete\": " << (runs[r].complete ? "true" : "false");
    if (const auto& l = runs[r].lifelong)  // NaN latencies (no order done) as null: JSON has no NaN
    {
      const auto number = [](double x) { return std::isnan(x) ? std::string("null") : std::to_string(x); };
      out << ", \"throughput_per_h\": " << l->throughput_per_h << ", \"latency_mean_s\": " << number(l->latency_mean_s)
          << ", \"latency_p95_s\": " << number(l->latency_p95_s) << ", \"utilisation_pct\": " << l->utilisation_pct
          << ", \"orders\": " << l->orders << ", \"orders_open\": " << l->orders_open;
    }
    out << ", \"loading\": {";
    std::size_t k = 0;
    for (const auto& [truck, sequence] : m.loading)
      out << (k++ ? ", " : "") << "\"" << truck << "\": \"" << sequence << "\"";
    out << "}}" << (r + 1 < runs.size() ? "," : "") << "\n";
  }
  out << "]\n";
}

warehouse_model::RunMetrics mean(const std::vector<RunResult>& runs)
{
  warehouse_model::RunMetrics m = runs.front().metrics;
  if (runs.size() == 1)
    return m;
  m = warehouse_model::RunMetrics();
  for (const RunResult& run : runs)
  {
    const warehouse_model::RunMetrics& r = run.metrics;
    m.distance_m += r.distance_m / runs.size();
    m.time_s += r.time_s / runs.size();
    m.pallets += r.pallets;
    m.idle_pct += r.idle_pct / runs.size();
    m.waiting_pct += r.waiting_pct / runs.size();
    m.deadlocks += r.deadlocks;
    m.collisions += r.collisions;
    m.order_violations += r.order_violations;
    m.lb_s = r.lb_s;
    m.lb_tight_s = r.lb_tight_s;
  }
  m.pallets /= static_cast<int>(runs.size());
  m.loading = runs.front().metrics.loading;
  return m;
}

warehouse_model::LifelongMetrics meanLifelong(const std::vector<RunResult>& runs)
{
  warehouse_model::LifelongMetrics m;
  const double n = static_cast<double>(runs.size());
  for (const RunResult& run : runs)
  {
    const warehouse_model::LifelongMetrics& r = *run.lifelong;
    m.warmup_s = r.warmup_s;
    m.window_s = r.window_s;
    m.throughput_per_h += r.throughput_per_h / n;
    m.latency_mean_s += r.latency_mean_s / n;
    m.latency_p95_s += r.latency_p95_s / n;
    m.utilisation_pct += r.utilisation_pct / n;
    m.orders += r.orders;
    m.orders_open += r.orders_open;
  }
  m.orders = static_cast<int>(std::lround(m.orders / n));  // the mean run's, as the rest
  m.orders_open = static_cast<int>(std::lround(m.orders_open / n));
  return m;
}

}  // namespace

int main(int argc, char** argv)
{
  CommandLine cli;
  try
  {
    cli = parseCommandLine(argc, argv);
  }
  catch (const std::invalid_argument& e)  // bad options: the message names the option
  {
    std::cerr << e.what() << "\n" << usage() << "\n";
    return 2;
  }
  if (cli.help)
  {
    std::cout << usage() << "\n";
    return 0;
  }
  try
  {
    RunConfig config = cli.config;
    const std::string& map = cli.map;
    const std::string& orders = cli.orders;
    const std::string& json = cli.json;
    const int runs = cli.runs;
    map_processing::GraphParams lanes;
    if (cli.single_lane)
      lanes.useSingleLanes();
    lanes.open_area_roadmaps = cli.roadmaps;
    // The lanes are built for the vehicles the simulator runs, load and all (--set load_length=1.2 ...).
    lanes.vehicle_length = config.sim.vehicle_length;
    lanes.vehicle_width = config.sim.vehicle_width;
    lanes.load_length = config.sim.load_length;
    lanes.load_width = config.sim.load_width;
    const map_processing::LaneGraph graph = map_processing::buildLaneGraph(map_processing::readFloorplan(map), lanes);
    const std::vector<mission_planner::TruckOrder> truck_orders =
      orders.empty() ? std::vector<mission_planner::TruckOrder>{} : mission_planner::readScenario(orders);
    mission_planner::validateAgainstMap(truck_orders, graph);
    const mission_planner::MissionPlan plan = mission_planner::makeMissions(truck_orders);

    std::vector<RunResult> results;
    const int first_seed = config.sim.seed;
    bool clean = true;
    for (int r = 0; r < runs; ++r)
    {
      config.sim.seed = first_seed + r;
      if (cli.mapd.tasks > 0)
      {
        mission_planner::TaskStreamParams tasks = cli.mapd;
        tasks.seed = static_cast<unsigned>(config.sim.seed);
        config.arrivals = mission_planner::generateTaskStream(graph, tasks);
      }
      if (config.duration_s > 0.0)
      {
        mission_planner::StreamParams stream = cli.stream;
        stream.seed = static_cast<unsigned>(config.sim.seed);
        config.arrivals = mission_planner::generateStream(graph, stream);
      }
      results.push_back(runBatch(graph, plan, config));
      if (r == 0)
        for (const std::string& line : results.back().notes)
          std::cerr << "warehousim: note: " << line << "\n";
      for (const std::string& line : results.back().report)
        std::cerr << "warehousim: seed " << config.sim.seed << ": " << line << "\n";
      for (const std::string& line : results.back().undeliverable)
        std::cerr << "warehousim: not deliverable: " << line << "\n";
      for (const std::string& line : results.back().broken)
        std::cerr << "warehousim: broken down: " << line << "\n";
      for (const std::string& line : results.back().stranded)
        std::cerr << "warehousim: stranded: " << line << "\n";
      // A lifelong run ends with orders under way: it is clean when nothing went wrong.
      clean = clean && (results.back().complete || results.back().lifelong) && results.back().report.empty();
      if (results.back().lifelong)
        std::cout << "seed " << config.sim.seed << ": " << warehouse_model::lifelongLine(*results.back().lifelong)
                  << "\n";
      if (cli.mapd.tasks > 0)
        std::cout << "seed " << config.sim.seed << ": " << mapdLine(results.back().metrics, cli.mapd) << "\n";
      if (cli.vehicle_stats)
        for (const std::string& line : results.back().vehicles)
          std::cout << "seed " << config.sim.seed << ": " << line << "\n";
    }
    const warehouse_model::RunMetrics m = mean(results);
    std::cout << warehouse_model::metricsLine(m) << "\n";
    if (results.front().lifelong)
      std::cout << warehouse_model::lifelongLine(meanLifelong(results)) << "\n";
    if (cli.mapd.tasks > 0)
      std::cout << mapdLine(m, cli.mapd) << "\n";
    for (const auto& [truck, sequence] : m.loading)
      std::cout << truck << ": " << sequence << "\n";
    if (!json.empty())
      writeJson(json, results);
    return clean ? 0 : 1;
  }
  catch (const std::exception& e)  // bad maps or orders: the message names file and line
  {
    std::cerr << e.what() << "\n";
  }
  return 2;
}
