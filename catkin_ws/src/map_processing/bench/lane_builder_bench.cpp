/// Lane-graph generation on the bundled maps (or the maps given as arguments), then on two
/// synthetic halls: a 40 x 30 m cluttered hall and a 120 x 80 m
/// hall with dozens of docks and racks. Prints one line per map:
///   map=<name> cells=<> nodes=<> arcs=<> build_ms=<> peak_rss_mb=<>
/// and never fails on time (exit status 1 only if a build throws).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"

#ifndef MAP_PROCESSING_MAPS
#define MAP_PROCESSING_MAPS "maps"
#endif

namespace
{
using map_processing::Floorplan;
using map_processing::Point2;
using map_processing::Polygon;
using map_processing::Station;
using map_processing::StationKind;

Polygon rectangle(double x0, double y0, double x1, double y1)
{
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Station station(StationKind kind, const std::string& name, double x, double y)
{
  Station s;
  s.kind = kind;
  s.name = name;
  s.position = {x, y};
  if (kind == StationKind::Loading)
    s.pallet_type = name.substr(name.rfind('-') + 1);
  return s;
}

/// 40 x 30 m: rack rows, pillars, a partition wall with a door, 4 loading stations behind it,
/// 3 trucks and 6 docks.
Floorplan clutteredHall()
{
  Floorplan plan;
  plan.source = "synthetic_40x30";
  plan.rooms = {rectangle(0, 0, 40, 30)};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r)
    {
      const double x0 = 7.0 + c * 10.5;
      const double y0 = 6.0 + r * 4.5;
      plan.obstacles.push_back(rectangle(x0, y0, x0 + 8.0, y0 + 1.2));
    }
  const Point2 pillars[] = {{6.0, 3.0}, {20.0, 3.5}, {35.0, 25.5}, {16.0, 26.0}};
  for (const Point2& p : pillars)
    plan.obstacles.push_back(rectangle(p.x - 0.2, p.y - 0.2, p.x + 0.2, p.y + 0.2));
  // Partition at x = 4 with a 3 m door between y = 12 and 15.
  plan.wall_lines = {{{4.0, 0.0}, {4.0, 12.0}}, {{4.0, 15.0}, {4.0, 30.0}}};
  const char* types = "ABCD";
  for (int k = 0; k < 4; ++k)
    plan.stations.push_back(station(StationKind::Loading, std::string("Loading-") + types[k], 2.0, 4.0 + 7.0 * k));
  for (int k = 0; k < 3; ++k)
    plan.stations.push_back(station(StationKind::Unloading, "Truck-" + std::to_string(k + 1), 12.0 + 10.0 * k, 29.0));
  for (int k = 0; k < 6; ++k)
    plan.stations.push_back(station(StationKind::Dock, "Dock-" + std::to_string(k + 1), 9.0 + 5.0 * k, 1.0));
  return plan;
}

/// 120 x 80 m: 8 x 12 racks, pillars, a partition with two doors, 12 loading stations,
/// 10 trucks and 40 docks.
Floorplan largeHall()
{
  Floorplan plan;
  plan.source = "synthetic_120x80";
  plan.rooms = {rectangle(0, 0, 120, 80)};
  for (int c = 0; c < 8; ++c)
    for (int r = 0; r < 12; ++r)
    {
      const double x0 = 12.0 + c * 13.0;
      const double y0 = 8.0 + r * 5.2;
      plan.obstacles.push_back(rectangle(x0, y0, x0 + 10.0, y0 + 1.5));
    }
  for (int k = 0; k < 10; ++k)
  {
    const double x = 15.0 + 10.0 * k;
    plan.obstacles.push_back(rectangle(x - 0.25, 4.75, x + 0.25, 5.25));
  }
  plan.wall_lines = {{{8.0, 0.0}, {8.0, 20.0}}, {{8.0, 24.0}, {8.0, 56.0}}, {{8.0, 60.0}, {8.0, 80.0}}};
  for (int k = 0; k < 12; ++k)
    plan.stations.push_back(
      station(StationKind::Loading, "Loading-" + std::string(1, static_cast<char>('A' + k)), 2.0, 5.0 + 6.0 * k));
  for (int k = 0; k < 10; ++k)
    plan.stations.push_back(station(StationKind::Unloading, "Truck-" + std::to_string(k + 1), 16.0 + 10.0 * k, 78.8));
  for (int k = 0; k < 40; ++k)
    plan.stations.push_back(station(StationKind::Dock, "Dock-" + std::to_string(k + 1), 12.0 + 2.5 * k, 1.2));
  return plan;
}

double peakRssMb()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

bool run(const Floorplan& plan)
{
  try
  {
    const auto start = std::chrono::steady_clock::now();
    const map_processing::LaneBuildResult result =
      map_processing::buildLaneGraphWithGrid(plan, map_processing::GraphParams());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("map=%s cells=%zu nodes=%zu arcs=%zu build_ms=%.1f peak_rss_mb=%.1f\n", plan.source.c_str(),
                result.grid.cells(), result.graph.nodes().size(), result.graph.arcs().size(), ms, peakRssMb());
    for (const std::string& warning : result.warnings)
      std::printf("  warning: %s\n", warning.c_str());
    return true;
  }
  catch (const std::exception& error)
  {
    std::printf("map=%s error=\"%s\"\n", plan.source.c_str(), error.what());
    return false;
  }
}

/// Runs one build in a child process, so that peak_rss_mb is that build's alone.
bool runAlone(const std::function<Floorplan()>& make_plan)
{
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0)
  {
    const bool ok = run(make_plan());
    std::fflush(stdout);
    std::_Exit(ok ? 0 : 1);
  }
  int status = 0;
  return child > 0 && waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> maps(argv + 1, argv + argc);
  if (maps.empty())
    maps = {MAP_PROCESSING_MAPS "/vmac2011.mif", MAP_PROCESSING_MAPS "/large.mif"};
  bool ok = true;
  for (const std::string& map : maps)
    ok = runAlone([&] { return map_processing::readFloorplan(map); }) && ok;
  ok = runAlone(clutteredHall) && ok;
  ok = runAlone(largeHall) && ok;
  return ok ? 0 : 1;
}
