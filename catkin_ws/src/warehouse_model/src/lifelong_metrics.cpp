#include "warehouse_model/lifelong_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace warehouse_model
{
LifelongMetrics lifelongMetrics(const std::vector<OrderRecord>& orders, const std::map<int, double>& delivered,
                                double warmup_s, double end_s, double idle_in_window_s, std::size_t vehicles)
{
  if (!(end_s > warmup_s) || vehicles == 0)
    throw std::invalid_argument("lifelong metrics: the run must outlast its warm-up (" + std::to_string(warmup_s) +
                                " s, run " + std::to_string(end_s) + " s) and have vehicles");
  LifelongMetrics m;
  m.warmup_s = warmup_s;
  m.window_s = end_s - warmup_s;
  int in_window = 0;
  for (const auto& [mission, at] : delivered)
    in_window += at >= warmup_s && at <= end_s;
  m.throughput_per_h = in_window * 3600.0 / m.window_s;
  std::vector<double> latencies;
  for (const OrderRecord& order : orders)
  {
    if (order.arrived < warmup_s || order.arrived >= end_s)
      continue;
    ++m.orders;
    double last = order.arrived;
    bool finished = true;
    for (int mission : order.missions)
    {
      const auto found = delivered.find(mission);
      if (found == delivered.end() || found->second > end_s)
      {
        finished = false;
        break;
      }
      last = std::max(last, found->second);
    }
    if (!finished)
      ++m.orders_open;
    else
      latencies.push_back(last - order.arrived);
  }
  m.latency_mean_s = m.latency_p95_s = std::nan("");
  if (!latencies.empty())
  {
    std::sort(latencies.begin(), latencies.end());
    double sum = 0.0;
    for (double l : latencies)
      sum += l;
    m.latency_mean_s = sum / static_cast<double>(latencies.size());
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(latencies.size())));
    m.latency_p95_s = latencies[std::max<std::size_t>(rank, 1) - 1];
  }
  const double fleet_s = m.window_s * static_cast<double>(vehicles);
  m.utilisation_pct = 100.0 * std::clamp(1.0 - idle_in_window_s / fleet_s, 0.0, 1.0);
  return m;
}

std::string settleLifelongWindow(double duration_s, double& warmup_s)
{
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s))
    return "duration_s: must be a finite number >= 0 (0: not a lifelong run)";
  if (warmup_s < 0.0)
    warmup_s = duration_s / 6.0;
  if (duration_s > 0.0 && !(warmup_s < duration_s))
    return "warmup_s: must be less than duration_s";
  return "";
}

std::map<int, double> deliveredByLoadingOrder(const std::vector<Delivery>& deliveries,
                                              const mission_planner::MissionPlan& plan, const std::set<int>& given_up)
{
  std::map<int, double> filled;
  for (const Delivery& delivery : deliveries)
  {
    const auto groups = plan.groups.find(delivery.truck);
    if (groups == plan.groups.end())
      continue;
    bool taken = false;
    for (const mission_planner::LoadingGroup& group : groups->second)
    {
      for (mission_planner::MissionId id : group.missions)
        if (!filled.count(id) && !given_up.count(id) && id >= 0 &&
            static_cast<std::size_t>(id) < plan.missions.size() &&
            plan.missions[static_cast<std::size_t>(id)].pallet_type == delivery.pallet_type)
        {
          filled[id] = delivery.time;
          taken = true;
          break;
        }
      if (taken)
        break;
    }
  }
  return filled;
}

std::string lifelongLine(const LifelongMetrics& m)
{
  char line[320];
  std::snprintf(line, sizeof line,
                "throughput_per_h=%.1f latency_mean_s=%.1f latency_p95_s=%.1f utilisation_pct=%.1f orders=%d "
                "orders_open=%d warmup_s=%.0f window_s=%.0f",
                m.throughput_per_h, m.latency_mean_s, m.latency_p95_s, m.utilisation_pct, m.orders, m.orders_open,
                m.warmup_s, m.window_s);
  return line;
}

}  // namespace warehouse_model
