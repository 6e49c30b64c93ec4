#include "warehouse_status/status_report.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace warehouse_status
{
namespace
{
/// Figures rounded as metricsLine prints them, so the YAML and the printed row agree.
double rounded(double value, int decimals)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return std::stod(text);
}

}  // namespace

std::string progressLine(const WarehouseState& state, double sim_advanced_s, double wall_elapsed_s)
{
  char factor[32] = "-";
  if (wall_elapsed_s > 0.0)
    std::snprintf(factor, sizeof factor, "%.1f", sim_advanced_s / wall_elapsed_s);
  char line[160];
  std::snprintf(line, sizeof line, "progress: %d/%d pallets delivered, sim %.1f s, real-time factor %s",
                state.palletsDelivered(), state.palletsOrdered(), state.now(), factor);
  std::string text = line;
  if (const std::optional<warehouse_model::LifelongMetrics> lifelong = state.lifelongMetrics())
  {
    std::snprintf(line, sizeof line, ", %.1f pallets/h, %d of %d orders open", lifelong->throughput_per_h,
                  lifelong->orders_open, lifelong->orders);
    text += line;
  }
  return text;
}

std::string reportYaml(const WarehouseState& state)
{
  const LiveMetrics live = state.metrics();
  const warehouse_model::RunMetrics& m = live.run;
  YAML::Emitter out;
  out.SetDoublePrecision(12);  // 1191.9, not 1191.9000000000001
  out << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value << state.mapName();
  out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "distance_m" << YAML::Value << rounded(m.distance_m, 1);
  out << YAML::Key << "time_s" << YAML::Value << rounded(m.time_s, 1);
  out << YAML::Key << "pallets" << YAML::Value << m.pallets;
  out << YAML::Key << "pallets_ordered" << YAML::Value << live.pallets_ordered;
  out << YAML::Key << "idle_pct" << YAML::Value << rounded(m.idle_pct, 2);
  out << YAML::Key << "waiting_pct" << YAML::Value << rounded(m.waiting_pct, 2);
  out << YAML::Key << "deadlocks" << YAML::Value << m.deadlocks;
  out << YAML::Key << "collisions" << YAML::Value << m.collisions;
  out << YAML::Key << "order_violations" << YAML::Value << m.order_violations;
  out << YAML::Key << "lb_s" << YAML::Value << rounded(m.lb_s, 1);
  out << YAML::Key << "lb_tight_s" << YAML::Value << rounded(m.lb_tight_s, 1);
  out << YAML::Key << "complete" << YAML::Value << live.complete;
  out << YAML::EndMap;
  if (const std::optional<warehouse_model::LifelongMetrics> lifelong = state.lifelongMetrics())
  {
    const warehouse_model::LifelongMetrics& l = *lifelong;
    out << YAML::Key << "lifelong" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "warmup_s" << YAML::Value << rounded(l.warmup_s, 1);
    out << YAML::Key << "window_s" << YAML::Value << rounded(l.window_s, 1);
    out << YAML::Key << "throughput_per_h" << YAML::Value << rounded(l.throughput_per_h, 1);
    // NaN (no order finished) as YAML's .nan
    out << YAML::Key << "latency_mean_s" << YAML::Value << rounded(l.latency_mean_s, 1);
    out << YAML::Key << "latency_p95_s" << YAML::Value << rounded(l.latency_p95_s, 1);
    out << YAML::Key << "utilisation_pct" << YAML::Value << rounded(l.utilisation_pct, 1);
    out << YAML::Key << "orders" << YAML::Value << l.orders;
    out << YAML::Key << "orders_open" << YAML::Value << l.orders_open;
    out << YAML::EndMap;
  }
  out << YAML::Key << "trucks" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, truck] : state.trucks())
  {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    const auto sequence = m.loading.find(name);
    out << YAML::Key << "loading" << YAML::Value << (sequence == m.loading.end() ? "" : sequence->second);
    out << YAML::Key << "pallets" << YAML::Value << YAML::BeginSeq;
    for (const LoadedPallet& pallet : truck.loaded)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "mission" << YAML::Value << pallet.mission << YAML::Key
          << "type" << YAML::Value << pallet.pallet_type << YAML::Key << "stop" << YAML::Value << pallet.stop
          << YAML::Key << "time_s" << YAML::Value << rounded(pallet.time, 2) << YAML::Key << "vehicle" << YAML::Value
          << pallet.vehicle << YAML::EndMap;
    out << YAML::EndSeq;
    out << YAML::Key << "visits" << YAML::Value << YAML::BeginSeq;
    const std::vector<VisitProgress> progress = state.visitProgress(truck);
    for (std::size_t k = 0; k < truck.visits.size(); ++k)
    {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "order" << YAML::Value << truck.visits[k].source << YAML::Key
          << "state" << YAML::Value << visitStateName(progress[k].state) << YAML::Key << "announced_s" << YAML::Value
          << rounded(truck.visits[k].announced_s, 2) << YAML::Key << "pallets" << YAML::Value
          << truck.visits[k].missions.size() << YAML::Key << "loaded" << YAML::Value << progress[k].loaded;
      if (progress[k].undeliverable > 0)
        out << YAML::Key << "undeliverable" << YAML::Value << progress[k].undeliverable;
      if (progress[k].state == VisitState::Left)
        out << YAML::Key << "left_s" << YAML::Value << rounded(progress[k].left_s, 2);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "vehicles" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, vehicle] : state.vehicles())
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "distance_m" << YAML::Value
        << rounded(vehicle.distance_m, 1) << YAML::Key << "moving_s" << YAML::Value << rounded(vehicle.last.moving_s, 1)
        << YAML::Key << "waiting_s" << YAML::Value << rounded(vehicle.last.waiting_s, 1) << YAML::Key << "idle_s"
        << YAML::Value << rounded(vehicle.last.idle_s, 1) << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "rejected_events" << YAML::Value << state.rejected();
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string reportMarkdown(const WarehouseState& state)
{
  const LiveMetrics live = state.metrics();
  const warehouse_model::RunMetrics& m = live.run;
  std::ostringstream out;
  char row[320];
  out << "# Run report: " << (state.mapName().empty() ? "(no map)" : state.mapName()) << "\n\n";
  out << "| distance (m) | time (s) | pallets | idle % | waiting % | deadlocks | collisions | order violations | "
         "lb (s) | lb tight (s) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|\n";
  std::snprintf(row, sizeof row, "| %.1f | %.1f | %d/%d | %.2f | %.2f | %d | %d | %d | %.1f | %.1f |\n", m.distance_m,
                m.time_s, m.pallets, live.pallets_ordered, m.idle_pct, m.waiting_pct, m.deadlocks, m.collisions,
                m.order_violations, m.lb_s, m.lb_tight_s);
  out << row << "\n";
  if (const std::optional<warehouse_model::LifelongMetrics> lifelong = state.lifelongMetrics())
    out << "Lifelong: " << warehouse_model::lifelongLine(*lifelong) << "\n\n";
  out << "| truck | loading (from the door) |\n|---|---|\n";
  for (const auto& [truck, sequence] : m.loading)
    out << "| " << truck << " | " << sequence << " |\n";
  out << "\n| truck | order | state | announced (s) | loaded | left (s) |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, truck] : state.trucks())
  {
    const std::vector<VisitProgress> progress = state.visitProgress(truck);
    for (std::size_t k = 0; k < truck.visits.size(); ++k)
    {
      std::snprintf(row, sizeof row, " | %.1f | %d/%zu | ", truck.visits[k].announced_s, progress[k].loaded,
                    truck.visits[k].missions.size());
      out << "| " << name << " | " << truck.visits[k].source << " | " << visitStateName(progress[k].state) << row;
      if (progress[k].state == VisitState::Left)
      {
        std::snprintf(row, sizeof row, "%.1f", progress[k].left_s);
        out << row;
      }
      out << " |\n";
    }
  }
  return out.str();
}

std::string writeReport(const WarehouseState& state, const std::string& dir, const std::string& stem)
{
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    return dir + ": cannot create (" + error.message() + ")";
  const std::pair<std::string, std::string> files[] = {{dir + "/" + stem + ".yaml", reportYaml(state)},
                                                       {dir + "/" + stem + ".md", reportMarkdown(state)}};
  for (const auto& [path, text] : files)
  {
    std::ofstream file(path);
    file << text;
    if (!file)
      return path + ": cannot write";
  }
  return "";
}

}  // namespace warehouse_status
