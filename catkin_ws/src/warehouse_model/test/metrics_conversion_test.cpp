// Table III's row as its message, without a master.
#include "warehouse_model/metrics_conversion.h"

#include <gtest/gtest.h>

namespace warehouse_model
{
namespace
{
TEST(MetricsConversionTest, EveryFigureOfTheRowAndTheLoadingSequences)
{
  RunMetrics m;
  m.distance_m = 818.5;
  m.time_s = 411.25;
  m.pallets = 12;
  m.idle_pct = 1.5;
  m.waiting_pct = 11.64;
  m.deadlocks = 1;
  m.collisions = 2;
  m.order_violations = 3;
  m.lb_s = 176.8;
  m.lb_tight_s = 350.9;
  m.loading = {{"Truck-1", "ABABBC"}, {"Truck-2", "BA-CCA-A"}};
  const warehouse_msgs::Metrics message = toMessage(m);
  EXPECT_EQ(message.distance_m, 818.5);
  EXPECT_EQ(message.time_s, 411.25);
  EXPECT_EQ(message.pallets, 12u);
  EXPECT_EQ(message.idle_pct, 1.5);
  EXPECT_EQ(message.waiting_pct, 11.64);
  EXPECT_EQ(message.deadlocks, 1u);
  EXPECT_EQ(message.collisions, 2u);
  EXPECT_EQ(message.order_violations, 3u);
  EXPECT_EQ(message.lb_s, 176.8);
  EXPECT_EQ(message.lb_tight_s, 350.9);
  EXPECT_EQ(message.loading, (std::vector<std::string>{"Truck-1: ABABBC", "Truck-2: BA-CCA-A"}));
  EXPECT_EQ(message.pallets_ordered, 0u) << "the caller's";
  EXPECT_FALSE(message.complete) << "the caller's";
}

TEST(MetricsConversionTest, EveryLifelongFigure)
{
  LifelongMetrics m;
  m.warmup_s = 300.0;
  m.window_s = 1500.0;
  m.throughput_per_h = 61.5;
  m.latency_mean_s = 410.25;
  m.latency_p95_s = 900.5;
  m.orders = 17;
  m.orders_open = 3;
  m.utilisation_pct = 72.5;
  const warehouse_msgs::LifelongMetrics message = toMessage(m);
  EXPECT_EQ(message.warmup_s, 300.0);
  EXPECT_EQ(message.window_s, 1500.0);
  EXPECT_EQ(message.throughput_per_h, 61.5);
  EXPECT_EQ(message.latency_mean_s, 410.25);
  EXPECT_EQ(message.latency_p95_s, 900.5);
  EXPECT_EQ(message.orders, 17u);
  EXPECT_EQ(message.orders_open, 3u);
  EXPECT_EQ(message.utilisation_pct, 72.5);
  EXPECT_FALSE(message.final);
}
}  // namespace
}  // namespace warehouse_model
