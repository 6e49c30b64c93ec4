#include "warehouse_model/metrics_conversion.h"

namespace warehouse_model
{
warehouse_msgs::Metrics toMessage(const RunMetrics& m)
{
  warehouse_msgs::Metrics message;
  message.distance_m = m.distance_m;
  message.time_s = m.time_s;
  message.pallets = static_cast<std::uint32_t>(m.pallets);
  message.idle_pct = m.idle_pct;
  message.waiting_pct = m.waiting_pct;
  message.deadlocks = static_cast<std::uint32_t>(m.deadlocks);
  message.collisions = static_cast<std::uint32_t>(m.collisions);
  message.order_violations = static_cast<std::uint32_t>(m.order_violations);
  message.lb_s = m.lb_s;
  message.lb_tight_s = m.lb_tight_s;
  for (const auto& [truck, sequence] : m.loading)
    message.loading.push_back(truck + ": " + sequence);
  return message;
}

warehouse_msgs::LifelongMetrics toMessage(const LifelongMetrics& m)
{
  warehouse_msgs::LifelongMetrics message;
  message.warmup_s = m.warmup_s;
  message.window_s = m.window_s;
  message.throughput_per_h = m.throughput_per_h;
  message.latency_mean_s = m.latency_mean_s;
  message.latency_p95_s = m.latency_p95_s;
  message.orders = static_cast<std::uint32_t>(m.orders);
  message.orders_open = static_cast<std::uint32_t>(m.orders_open);
  message.utilisation_pct = m.utilisation_pct;
  return message;
}

}  // namespace warehouse_model
