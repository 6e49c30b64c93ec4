#include "warehouse_model/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace warehouse_model
{
void addVehicleShares(RunMetrics& m, double idle_s, double waiting_s, double fleet)
{
  if (m.time_s > 0.0)
  {
    m.idle_pct += 100.0 * idle_s / m.time_s / fleet;
    m.waiting_pct += 100.0 * waiting_s / m.time_s / fleet;
  }
}

std::string metricsLine(const RunMetrics& m)
{
  char line[320];
  std::snprintf(line, sizeof line,
                "distance_m=%.1f time_s=%.1f pallets=%d idle_pct=%.2f waiting_pct=%.2f deadlocks=%d collisions=%d "
                "order_violations=%d lb_s=%.1f lb_tight_s=%.1f",
                m.distance_m, m.time_s, m.pallets, m.idle_pct, m.waiting_pct, m.deadlocks, m.collisions,
                m.order_violations, m.lb_s, m.lb_tight_s);
  return line;
}

std::map<std::string, std::string> loadingSequences(const std::vector<Delivery>& deliveries,
                                                    const mission_planner::MissionPlan& plan)
{
  std::map<std::string, std::string> sequences;
  std::map<std::string, std::size_t> delivered;
  for (const Delivery& delivery : deliveries)
  {
    std::string& sequence = sequences[delivery.truck];
    const auto groups = plan.groups.find(delivery.truck);
    if (groups != plan.groups.end())
    {
      // A '-' after each complete group, as Table II writes it.
      std::size_t boundary = 0;
      for (const mission_planner::LoadingGroup& group : groups->second)
      {
        boundary += group.missions.size();
        if (delivered[delivery.truck] == boundary && boundary > 0)
          sequence += '-';
      }
    }
    sequence += delivery.pallet_type;
    ++delivered[delivery.truck];
  }
  // Table II reads from the truck's door: stop 1 first, the last pallet loaded first.
  for (auto& [truck, sequence] : sequences)
    std::reverse(sequence.begin(), sequence.end());
  return sequences;
}

double timeLowerBound(const map_processing::LaneGraph& graph, const mission_planner::MissionPlan& plan,
                      const TimingModel& params, std::size_t vehicles)
{
  using map_processing::NodeId;
  using map_processing::NodeKind;
  const std::vector<NodeId> docks = graph.stations(NodeKind::Dock);
  const double lifts = params.vehicle.lift_up_s + params.vehicle.lift_down_s;
  double loaded_work = 0.0, longest_single = 0.0, production = 0.0;
  std::map<NodeId, int> pallets_at;
  for (const mission_planner::Mission& mission : plan.missions)
  {
    const NodeId truck = graph.findStation(mission.truck);
    double best_loaded = std::numeric_limits<double>::infinity(), best_single = best_loaded;
    NodeId best_station = map_processing::kNoNode;
    for (NodeId loading : graph.stations(NodeKind::Loading))
    {
      if (graph.node(loading).pallet_type != mission.pallet_type || truck == map_processing::kNoNode)
        continue;
      const double loaded = graph.shortestPath(loading, truck).length;
      double from_dock = std::numeric_limits<double>::infinity();
      for (NodeId dock : docks)
        from_dock = std::min(from_dock, graph.shortestPath(dock, loading).length);
      if (loaded < best_loaded)
      {
        best_loaded = loaded;
        best_station = loading;
      }
      best_single = std::min(best_single, from_dock + loaded);
    }
    if (best_station == map_processing::kNoNode || !std::isfinite(best_single))
      continue;  // undeliverable: bounds only what can be done
    loaded_work += best_loaded / params.vehicle.speed + lifts;
    longest_single = std::max(longest_single, best_single / params.vehicle.speed + lifts);
    ++pallets_at[best_station];
  }
  for (const auto& [station, count] : pallets_at)
    production = std::max(
      production, (count - 1) * (params.vehicle.lift_up_s + params.production_delay_s) + params.vehicle.lift_up_s);
  return std::max({vehicles ? loaded_work / static_cast<double>(vehicles) : 0.0, longest_single, production});
}

}  // namespace warehouse_model
