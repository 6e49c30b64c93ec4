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

}  // namespace warehouse_model
