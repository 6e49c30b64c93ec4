/// `make bench-scale`: the fleet grown until its map saturates, with what each step of the control loop costs.
///
/// - pibt2's warehouse (maps/mapf, 3 m cells), the MAPD experiment (500 tasks at task frequency 10,
///   grid-comparable) with 10 to 50 vehicles (its 50 endpoints): tasks per step;
/// - maps/xl (make_xl.py: 200 x 150 m, 584 docks), a lifelong stream of truck orders:
///   pallets per hour, order latency, waiting, over a simulated hour with 10 to 500 vehicles.
///
/// Per run: throughput, latency (lifelong), waiting %, wall seconds per simulated hour, peak memory (each run in a
/// process of its own), and the cost of the planner's dispatches (assignment), of the scheduler's timed planning (each
/// joint re-plan or route planned alone) and of the rest of its handling of each event (grant: the supervisor's
/// decisions and their bookkeeping), median and p99. Writes the MAPD curve as an SVG plot
/// (docs/scale_mapd.svg, given as the first argument) and xl's (docs/scale_xl.svg, the second). Prints figures, never
/// fails on them.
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
  char text[400];
  const auto ms = [](const std::vector<double>& s, double q) { return 1e3 * quantile(s, q); };
  std::snprintf(text, sizeof text,
                "wall_s_per_sim_h=%.1f assignment_ms_median=%.2f assignment_ms_p99=%.2f planning_ms_median=%.2f "
                "planning_ms_p99=%.2f grant_ms_median=%.3f grant_ms_p99=%.2f",
                simulated_s > 0.0 ? r.wall_s * 3600.0 / simulated_s : 0.0, ms(r.assignment_s, 0.5),
                ms(r.assignment_s, 0.99), ms(r.planning_s, 0.5), ms(r.planning_s, 0.99), ms(r.grant_s, 0.5),
                ms(r.grant_s, 0.99));
  return text;
}

/// A throughput curve against the fleet, with published figures (red squares) beside it if any.
struct Plot
{
  std::string title, curve_label, reference_label;
  double xmax = 55, xstep = 10, ymax = 2.0, ystep = 0.5;
  std::vector<Point> points, reference;
};

void writeSvg(const std::string& path, const Plot& plot)
{
  const double w = 480, h = 320, left = 60, bottom = 40, xmax = plot.xmax * 1.1, ymax = plot.ymax;
  const auto px = [&](double v) { return left + (w - left - 20) * v / xmax; };
  const auto py = [&](double t) { return h - bottom - (h - bottom - 20) * t / ymax; };
  std::ofstream svg(path);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << py(0) << "\" x2=\"" << px(xmax) << "\" y2=\"" << py(0)
      << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << py(0) << "\" x2=\"" << left << "\" y2=\""
      << py(ymax) << "\" stroke=\"black\"/>\n";
  for (double v = 0; v <= plot.xmax + 1e-9; v += plot.xstep)
    svg << "<text x=\"" << px(v) - 6 << "\" y=\"" << py(0) + 16 << "\">" << v << "</text>\n";
  for (double t = 0.0; t <= ymax + 1e-9; t += plot.ystep)
    svg << "<text x=\"" << left - 34 << "\" y=\"" << py(t) + 4 << "\">" << t << "</text>\n";
  svg << "<text x=\"" << px(plot.xmax * 0.4) << "\" y=\"" << h - 6 << "\">vehicles</text>\n<text x=\"4\" y=\"14\">"
      << plot.title << "</text>\n<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"";
  for (const Point& p : plot.points)
    svg << px(p.vehicles) << "," << py(p.throughput) << " ";
  svg << "\"/>\n";
  for (const Point& p : plot.points)
    svg << "<circle cx=\"" << px(p.vehicles) << "\" cy=\"" << py(p.throughput) << "\" r=\"3\" fill=\"#1f77b4\"/>\n";
  for (const Point& p : plot.reference)
    svg << "<rect x=\"" << px(p.vehicles) - 3 << "\" y=\"" << py(p.throughput) - 3
        << "\" width=\"6\" height=\"6\" fill=\"#d62728\"/>\n";
  svg << "<text x=\"" << px(plot.xmax * 0.04) << "\" y=\"" << py(ymax * 0.95) << "\" fill=\"#1f77b4\">"
      << plot.curve_label << "</text>\n";
  if (!plot.reference.empty())
    svg << "<text x=\"" << px(plot.xmax * 0.04) << "\" y=\"" << py(ymax * 0.875) << "\" fill=\"#d62728\">"
        << plot.reference_label << "</text>\n";
  svg << "</svg>\n";
}

}  // namespace

int main(int argc, char** argv)
{
  // The plots: the MAPD curve, then maps/xl's.
  const std::string svg = argc > 1 ? argv[1] : "", xl_svg = argc > 2 ? argv[2] : "";
  Plot mapd{"tasks per step (pibt2 warehouse, 500 tasks, frequency 10)",
            "tpg, grid-comparable",
            "pibt2 PIBT (published)",
            55,
            10,
            2.0,
            0.5,
            {},
            {{10, 0.44}, {50, 1.69}}};
  std::vector<Point>& curve = mapd.points;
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
    writeSvg(svg, mapd);
    std::printf("warehousim scale: the MAPD curve in %s\n", svg.c_str());
  }
  const map_processing::LaneGraph xl = map_processing::buildLaneGraph(
    map_processing::readFloorplan(WAREHOUSIM_MAPS "/xl.mif"), map_processing::GraphParams());
  Plot xl_plot{
    "pallets per hour (maps/xl, a simulated hour of lifelong truck orders)", "tpg", "", 500, 100, 250, 50, {}, {}};
  for (std::size_t vehicles : {10, 25, 50, 100, 200, 500})
  {
    const double throughput =
      inChild("warehousim scale map=xl lifelong vehicles=" + std::to_string(vehicles),
              [&](double& out)
              {
                warehousim::RunConfig config;
                warehousim::selectSupervisor(config, "tpg");
                config.vehicles = vehicles;
                mission_planner::StreamParams stream;
                stream.pallets_per_hour = 6.0 * static_cast<double>(vehicles);  // more than they can carry
                stream.duration_s = 3600.0;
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
                              r.lifelong ? r.lifelong->utilisation_pct : 0.0, r.metrics.waiting_pct,
                              r.metrics.deadlocks, r.metrics.collisions);
                return std::string(line) + costs(r, config.duration_s);
              });
    xl_plot.points.push_back({static_cast<double>(vehicles), throughput});
  }
  if (!xl_svg.empty())
  {
    writeSvg(xl_svg, xl_plot);
    std::printf("warehousim scale: the xl curve in %s\n", xl_svg.c_str());
  }
  return 0;
}
