#include "warehousim/hall_check.h"

#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>
#include <map_processing/well_formed.h>
#include <mission_planner/mission.h>
#include <mission_planner/truck_order.h>
#include <task_scheduler/resource_well_formed.h>
#include <task_scheduler/route_geometry.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace warehousim
{
namespace
{
using map_processing::LaneGraph;
using map_processing::NodeId;
using map_processing::NodeKind;

std::string at(map_processing::Point2 p)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

/// Every dock reaches every station and comes back.
void checkReach(const LaneGraph& graph, std::vector<std::string>& problems)
{
  std::vector<NodeId> stations = graph.stations(NodeKind::Loading);
  for (NodeId truck : graph.stations(NodeKind::Unloading))
    stations.push_back(truck);
  for (NodeId dock : graph.stations(NodeKind::Dock))
  {
    const std::vector<double> out = graph.distancesFrom(dock);
    for (NodeId station : stations)
    {
      if (!std::isfinite(out[station]))
        problems.push_back(graph.node(dock).name + " cannot reach " + graph.node(station).name);
      else if (!std::isfinite(graph.distancesFrom(station)[dock]))
        problems.push_back(graph.node(station).name + " cannot get back to " + graph.node(dock).name);
    }
  }
}

/// Lanes keep the footprint's half-width and the margin from walls and obstacles, and a vehicle turning in
/// place at a node (any heading) its half-diagonal.
void checkClearance(const map_processing::LaneBuildResult& built, const map_processing::GraphParams& params,
                    std::vector<std::string>& problems)
{
  const double along = params.clearance() - 1e-6;
  for (const map_processing::LaneArc& arc : built.graph.arcs())
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const map_processing::Point2 a = arc.points[k - 1], b = arc.points[k];
      const int samples = std::max(1, static_cast<int>(std::ceil(map_processing::distance(a, b) / 0.02)));
      bool clear = true;
      for (int s = 0; s <= samples && clear; ++s)
      {
        const map_processing::Point2 p = a + (static_cast<double>(s) / samples) * (b - a);
        clear = built.grid.clearanceAt(p) >= along;
        if (!clear)
          problems.push_back("arc " + std::to_string(arc.id) + " comes within " +
                             std::to_string(built.grid.clearanceAt(p)) + " m of a wall at " + at(p));
      }
    }
  // The grid understates distances by up to 0.7 of a cell (map_processing's README): allow for it.
  const double turning = 0.5 * std::hypot(params.footprintLength(), params.footprintWidth()) - 0.7 * built.resolution;
  for (const map_processing::LaneNode& node : built.graph.nodes())
    if (built.grid.clearanceAt(node.position) < turning)
      problems.push_back("a vehicle turning at node " + std::to_string(node.id) +
                         (node.name.empty() ? "" : " (" + node.name + ")") + " at " + at(node.position) +
                         " touches a wall (" + std::to_string(built.grid.clearanceAt(node.position)) + " m clear)");
}

bool runOk(const RunResult& run, std::size_t pallets, std::string& problem)
{
  const warehouse_model::RunMetrics& m = run.metrics;
  std::ostringstream why;
  if (!run.complete)
    why << " incomplete (" << m.pallets << " of " << pallets << " pallets)";
  if (m.deadlocks)
    why << " deadlocks=" << m.deadlocks;
  if (m.collisions)
    why << " collisions=" << m.collisions;
  if (m.order_violations)
    why << " order_violations=" << m.order_violations;
  if (m.lost_or_duplicated)
    why << " lost_or_duplicated=" << m.lost_or_duplicated;
  for (const std::string& line : run.report)
    why << "\n    " << line;
  for (const std::string& line : run.undeliverable)
    why << "\n    not deliverable: " << line;
  problem = why.str();
  return run.complete && run.report.empty() && m.deadlocks == 0 && m.collisions == 0 && m.order_violations == 0 &&
         m.lost_or_duplicated == 0;
}

}  // namespace

bool HallCheck::delivered() const
{
  return built && !runs.empty() && std::all_of(runs.begin(), runs.end(), [](const HallRun& r) { return r.ok; });
}

HallCheck checkHall(const std::string& mif, const std::string& orders_dir, const HallCheckOptions& options)
{
  HallCheck out;
  map_processing::GraphParams params;
  params.load_length = options.load_length;
  params.load_width = options.load_width;
  map_processing::LaneBuildResult built;
  mission_planner::MissionPlan plan;
  try
  {
    built = map_processing::buildLaneGraphWithGrid(map_processing::readFloorplan(mif), params);
    const std::vector<mission_planner::TruckOrder> orders = mission_planner::readScenario(orders_dir);
    mission_planner::validateAgainstMap(orders, built.graph);
    plan = mission_planner::makeMissions(orders);
  }
  catch (const std::exception& e)
  {
    out.problems.push_back(std::string("does not build: ") + e.what());
    return out;
  }
  out.built = true;
  const LaneGraph& graph = built.graph;
  out.docks = graph.stations(NodeKind::Dock).size();
  if (graph.components() != 1)
    out.problems.push_back("lanes in " + std::to_string(graph.components()) + " components");
  checkReach(graph, out.problems);
  checkClearance(built, params, out.problems);
  out.well_formed = map_processing::wellFormedReport(graph).line;
  const task_scheduler::PhysicalModel physical =
    task_scheduler::buildPhysicalModel(graph, task_scheduler::ArcSpacing::of(graph.footprint()));
  out.resources_well_formed = task_scheduler::wellFormed(*physical.model).line;
  for (const task_scheduler::CrampedEndpoint& cramped : physical.cramped)
    out.notes.push_back(cramped.text);

  std::vector<std::size_t> counts = options.vehicles;
  if (counts.empty())
    counts = {1, 2, (out.docks + 1) / 2, out.docks};
  for (std::size_t& n : counts)
    n = std::max<std::size_t>(1, std::min(n, out.docks));
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  for (const std::string& supervisor : options.supervisors)
    for (std::size_t n : counts)
    {
      HallRun run;
      run.supervisor = supervisor;
      run.vehicles = n;
      RunConfig config;
      selectSupervisor(config, supervisor);
      config.vehicles = n;
      config.sim.seed = options.seed;
      config.sim.load_length = options.load_length;
      config.sim.load_width = options.load_width;
      try
      {
        const RunResult result = runBatch(graph, plan, config);
        run.metrics = result.metrics;
        run.ok = runOk(result, plan.missions.size(), run.problem);
      }
      catch (const std::exception& e)
      {
        run.problem = std::string(" failed: ") + e.what();
      }
      if (!run.ok)
        out.problems.push_back(supervisor + " with " + std::to_string(n) + " vehicles:" + run.problem);
      out.runs.push_back(std::move(run));
    }
  return out;
}

}  // namespace warehousim
