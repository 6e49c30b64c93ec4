/// Real-time factor of the physics world: 4, 16 and 64 vehicles driving on vmac2011 and the large
/// map, with and without laser scans (at laser_rate_hz for every vehicle). Vehicles beyond the
/// map's docks start on free lane-graph points (startPoses). Prints one row per configuration.
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "ode_simulator/world.h"

namespace
{
using ode_simulator::World;

struct Row
{
  double rtf = 0.0;
  std::size_t collisions = 0;
  std::size_t beams = 0;
};

Row run(const map_processing::Floorplan& plan, const map_processing::LaneGraph& graph, std::size_t vehicles, bool laser,
        double sim_seconds)
{
  ode_simulator::WorldParams params;
  params.laser = laser;
  World world(plan, graph, params, ode_simulator::startPoses(graph, vehicles));
  const double step = params.step_s;
  const int steps = static_cast<int>(std::lround(sim_seconds / step));
  const int scan_every = std::max(1, static_cast<int>(std::lround(1.0 / (params.laser_rate_hz * step))));
  Row row;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i)
  {
    const double t = i * step;
    // Every vehicle drives up to 1 m ahead of its start and back, weaving (+-0.2 rad): clear of the
    // walls of the dock alcoves, so the figures are mostly free driving.
    for (std::size_t v = 0; v < vehicles; ++v)
      world.setTwist(v, {0.5 * std::sin(t), 0.1 * std::cos(0.5 * t + 0.3 * v)});
    world.step(step);
    if (laser && i % scan_every == 0)
      for (std::size_t v = 0; v < vehicles; ++v)
        row.beams += world.scan(v).ranges.size();
    row.collisions += world.takeCollisions().size();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.rtf = sim_seconds / wall;
  return row;
}

}  // namespace

int main()
{
  std::printf("%-10s %8s %6s %14s %10s %12s\n", "map", "vehicles", "laser", "real_time_x", "collisions", "beams");
  for (const std::string name : {"vmac2011", "large"})
  {
    const map_processing::Floorplan plan = map_processing::readFloorplan(ODE_SIMULATOR_MAPS "/" + name + ".mif");
    const map_processing::LaneGraph graph = map_processing::buildLaneGraph(plan, map_processing::GraphParams());
    for (std::size_t vehicles : {4, 16, 64})
      for (bool laser : {false, true})
      {
        const double sim_seconds = vehicles <= 4 ? 60.0 : vehicles <= 16 ? 20.0 : 10.0;
        const Row row = run(plan, graph, vehicles, laser, sim_seconds);
        std::printf("%-10s %8zu %6s %14.1f %10zu %12zu\n", name.c_str(), vehicles, laser ? "on" : "off", row.rtf,
                    row.collisions, row.beams);
        std::fflush(stdout);
      }
  }
  return 0;
}
