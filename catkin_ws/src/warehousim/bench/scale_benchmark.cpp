/// `make bench-scale`: the fleet grown until its map saturates, with what each step of the control loop costs.
///
/// - pibt2's warehouse (maps/mapf, 3 m cells), the MAPD experiment (500 tasks at task frequency 10,
///   grid-comparable) with 10 to 50 vehicles (its 50 endpoints): tasks per step;
/// - maps/xl (make_xl.py: 200 x 150 m, 584 docks), a lifelong stream of truck orders, with 50 to 500 vehicles:
///   pallets per hour, order latency, waiting.
///
/// Per run: throughput, latency (lifelong), waiting %, wall seconds per simulated hour, peak memory (each run in a
/// process of its own), and the cost of the planner's dispatches (assignment) and of the scheduler's handling of
/// each event (routing, timed planning, grants), median and p99. Writes the MAPD curve as an SVG plot
/// (docs/scale_mapd.svg, given as the first argument). Prints figures, never fails on them.
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "pibt2_warehouse.h"
#include "warehousim/batch_run.h"

namespace
{

double quantile(std::vector<double> values, double q)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(rank, values.size() - 1)];
}

struct Point
{
  double vehicles = 0.0, throughput = 0.0;
};

/// Runs one case in a process of its own (its peak memory is its own), prints its line; the throughput comes back
/// through a pipe.
template <typename Run>
double inChild(const std::string& label, Run run)
{
  int fds[2];
  if (::pipe(fds) != 0)
    return 0.0;
  std::fflush(stdout);
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::close(fds[0]);
    double throughput = 0.0;
    const std::string line = run(throughput);
    std::printf("%s %s", label.c_str(), line.c_str());
    std::fflush(stdout);
    if (::write(fds[1], &throughput, sizeof throughput) != sizeof throughput)
      std::_Exit(1);
    std::_Exit(0);
  }
  ::close(fds[1]);
  double throughput = 0.0;
  if (::read(fds[0], &throughput, sizeof throughput) != sizeof throughput)
    throughput = 0.0;
  ::close(fds[0]);
  int status = 0;
  struct rusage usage
  {
  };
  ::wait4(child, &status, 0, &usage);
  std::printf(" peak_mb=%.0f\n", usage.ru_maxrss / 1024.0);
  std::fflush(stdout);
  return throughput;
}

std::string costs(const warehousim::RunResult& r, double simulated_s)
{
  char text[320];
  std::snprintf(text, sizeof text,
                "wall_s_per_sim_h=%.1f assignment_ms_median=%.2f assignment_ms_p99=%.2f scheduling_ms_median=%.3f "
                "scheduling_ms_p99=%.2f",
                simulated_s > 0.0 ? r.wall_s * 3600.0 / simulated_s : 0.0, 1e3 * quantile(r.assignment_s, 0.5),
                1e3 * quantile(r.assignment_s, 0.99), 1e3 * quantile(r.scheduling_s, 0.5),
                1e3 * quantile(r.scheduling_s, 0.99));
  return text;
}

void writeSvg(const std::string& path, const std::vector<Point>& points)
{
  // tasks per step against vehicles, pibt2's PIBT figures beside it.
  const double w = 480, h = 320, left = 60, bottom = 40, xmax = 55, ymax = 2.0;
  const auto px = [&](double v) { return left + (w - left - 20) * v / xmax; };
  const auto py = [&](double t) { return h - bottom - (h - bottom - 20) * t / ymax; };
  std::ofstream svg(path);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << py(0) << "\" x2=\"" << px(xmax) << "\" y2=\"" << py(0)
      << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << py(0) << "\" x2=\"" << left << "\" y2=\""
      << py(ymax) << "\" stroke=\"black\"/>\n";
  for (int v = 0; v <= 50; v += 10)
    svg << "<text x=\"" << px(v) - 6 << "\" y=\"" << py(0) + 16 << "\">" << v << "</text>\n";
  for (double t = 0.0; t <= ymax + 1e-9; t += 0.5)
    svg << "<text x=\"" << left - 30 << "\" y=\"" << py(t) + 4 << "\">" << t << "</text>\n";
  svg << "<text x=\"" << px(20) << "\" y=\"" << h - 6 << "\">vehicles</text>\n<text x=\"4\" y=\"14\">tasks per step"
      << " (pibt2 warehouse, 500 tasks, frequency 10)</text>\n<polyline fill=\"none\" stroke=\"#1f77b4\" "
      << "stroke-width=\"2\" points=\"";
  for (const Point& p : points)
    svg << px(p.vehicles) << "," << py(p.throughput) << " ";
  svg << "\"/>\n";
  for (const Point& p : points)
    svg << "<circle cx=\"" << px(p.vehicles) << "\" cy=\"" << py(p.throughput) << "\" r=\"3\" fill=\"#1f77b4\"/>\n";
  // The published PIBT figures (10 and 50 agents).
  for (const Point& p : {Point{10, 0.44}, Point{50, 1.69}})
    svg << "<rect x=\"" << px(p.vehicles) - 3 << "\" y=\"" << py(p.throughput) - 3
        << "\" width=\"6\" height=\"6\" fill=\"#d62728\"/>\n";
  svg << "<text x=\"" << px(2) << "\" y=\"" << py(1.9) << "\" fill=\"#1f77b4\">tpg, grid-comparable</text>\n<text x=\""
      << px(2) << "\" y=\"" << py(1.75) << "\" fill=\"#d62728\">pibt2 PIBT (published)</text>\n</svg>\n";
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string svg = argc > 1 ? argv[1] : "";
  std::vector<Point> curve;
  {
    const map_processing::LaneGraph grid = warehousim::pibt2Warehouse(3.0);
    for (std::size_t vehicles : {10, 20, 30, 40, 50})
    {
      const double throughput =
        inChild("warehousim scale map=pibt2_warehouse mapd grid-comparable vehicles=" + std::to_string(vehicles),
                [&](double& out)
                {
                  warehousim::RunConfig config;
                  warehousim::selectSupervisor(config, "tpg");
                  config.planner.release = "unordered";
                  config.vehicles = vehicles;
                  warehousim::makeGridComparable(config.sim);
                  mission_planner::TaskStreamParams tasks;
                  tasks.step_s = 3.0 / config.sim.speed;
                  config.arrivals = mission_planner::generateTaskStream(grid, tasks);
                  const warehousim::RunResult r = warehousim::runBatch(grid, mission_planner::MissionPlan(), config);
                  out = r.metrics.time_s > 0.0 ? r.metrics.pallets / (r.metrics.time_s / tasks.step_s) : 0.0;
                  char line[200];
                  std::snprintf(line, sizeof line, "tasks_per_step=%.3f waiting_pct=%.1f deadlocks=%d collisions=%d ",
                                out, r.metrics.waiting_pct, r.metrics.deadlocks, r.metrics.collisions);
                  return std::string(line) + costs(r, r.metrics.time_s);
                });
      curve.push_back({static_cast<double>(vehicles), throughput});
    }
  }
  if (!svg.empty())
  {
    writeSvg(svg, curve);
    std::printf("warehousim scale: the MAPD curve in %s\n", svg.c_str());
  }
  const map_processing::LaneGraph xl = map_processing::buildLaneGraph(
    map_processing::readFloorplan(WAREHOUSIM_MAPS "/xl.mif"), map_processing::GraphParams());
  for (std::size_t vehicles : {50, 100, 200, 500})
    inChild("warehousim scale map=xl lifelong vehicles=" + std::to_string(vehicles),
            [&](double& out)
            {
              warehousim::RunConfig config;
              warehousim::selectSupervisor(config, "tpg");
              config.vehicles = vehicles;
              mission_planner::StreamParams stream;
              stream.pallets_per_hour = 6.0 * static_cast<double>(vehicles);  // more than they can carry
              stream.duration_s = 1800.0;
              config.arrivals = mission_planner::generateStream(xl, stream);
              config.duration_s = stream.duration_s;
              config.warmup_s = 600.0;
              const warehousim::RunResult r = warehousim::runBatch(xl, mission_planner::MissionPlan(), config);
              out = r.lifelong ? r.lifelong->throughput_per_h : 0.0;
              char line[320];
              std::snprintf(line, sizeof line,
                            "throughput_per_h=%.1f latency_mean_s=%.0f utilisation_pct=%.1f waiting_pct=%.1f "
                            "deadlocks=%d collisions=%d ",
                            out, r.lifelong ? r.lifelong->latency_mean_s : 0.0,
                            r.lifelong ? r.lifelong->utilisation_pct : 0.0, r.metrics.waiting_pct, r.metrics.deadlocks,
                            r.metrics.collisions);
              return std::string(line) + costs(r, config.duration_s);
            });
  return 0;
}
