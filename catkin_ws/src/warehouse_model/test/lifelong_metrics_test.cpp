// Lifelong figures by hand: the warm-up left out, latencies of finished orders, open ones counted.
#include <gtest/gtest.h>

#include <cmath>

#include "warehouse_model/lifelong_metrics.h"
#include "warehouse_model/stall_watch.h"

namespace warehouse_model
{
namespace
{
TEST(LifelongMetricsTest, RatesOfTheWindowAfterTheWarmUp)
{
  // Four orders: one before the warm-up ends (left out of the orders, its pallets delivered in the window still
  // count as throughput), two finished in the window, one still open at the end.
  const std::vector<OrderRecord> orders = {{50.0, {0, 1}}, {200.0, {2}}, {300.0, {3, 4}}, {900.0, {5}}};
  const std::map<int, double> delivered = {{0, 90.0}, {1, 150.0}, {2, 260.0}, {3, 400.0}, {4, 500.0}};
  const LifelongMetrics m = lifelongMetrics(orders, delivered, 100.0, 1000.0, 900.0, 2);
  EXPECT_DOUBLE_EQ(m.window_s, 900.0);
  EXPECT_DOUBLE_EQ(m.throughput_per_h, 4 * 3600.0 / 900.0);  // missions 1-4 within [100, 1000]
  EXPECT_EQ(m.orders, 3);
  EXPECT_EQ(m.orders_open, 1);
  EXPECT_DOUBLE_EQ(m.latency_mean_s, (60.0 + 200.0) / 2);
  EXPECT_DOUBLE_EQ(m.latency_p95_s, 200.0);
  EXPECT_DOUBLE_EQ(m.utilisation_pct, 50.0);  // 900 idle of 1800 vehicle seconds
  EXPECT_EQ(lifelongLine(m),
            "throughput_per_h=16.0 latency_mean_s=130.0 latency_p95_s=200.0 utilisation_pct=50.0 orders=3 "
            "orders_open=1 warmup_s=100 window_s=900");
}

TEST(LifelongMetricsTest, NearestRankP95AndNothingToMeasure)
{
  std::vector<OrderRecord> orders;
  std::map<int, double> delivered;
  for (int i = 0; i < 40; ++i)  // latencies 1..40 s
  {
    orders.push_back({100.0 + i, {i}});
    delivered[i] = 100.0 + i + (i + 1);
  }
  const LifelongMetrics m = lifelongMetrics(orders, delivered, 0.0, 1000.0, 0.0, 1);
  EXPECT_DOUBLE_EQ(m.latency_p95_s, 38.0);  // rank ceil(0.95 * 40) = 38
  EXPECT_DOUBLE_EQ(m.utilisation_pct, 100.0);
  const LifelongMetrics none = lifelongMetrics({}, {}, 0.0, 10.0, 10.0, 1);
  EXPECT_EQ(none.orders, 0);
  EXPECT_TRUE(std::isnan(none.latency_mean_s));  // no order finished: no latency, not a latency of 0
  EXPECT_TRUE(std::isnan(none.latency_p95_s));
  EXPECT_NE(lifelongLine(none).find("latency_mean_s=nan"), std::string::npos);
  EXPECT_DOUBLE_EQ(none.throughput_per_h, 0.0);
  EXPECT_DOUBLE_EQ(none.utilisation_pct, 0.0);
  EXPECT_THROW(lifelongMetrics({}, {}, 10.0, 10.0, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(lifelongMetrics({}, {}, 0.0, 10.0, 0.0, 0), std::invalid_argument);
}

TEST(StallWatchTest, NobodyMovingWithWorkLeftCountsFromWhenTheWorkCame)
{
  StallWatch watch(120.0);
  EXPECT_FALSE(watch.check(0.0, true, 0.0));
  EXPECT_FALSE(watch.check(100.0, true, 90.0));
  EXPECT_TRUE(watch.check(211.0, true, 90.0));  // 121 s without movement, work all along: a stall, once
  EXPECT_FALSE(watch.check(250.0, true, 90.0));
  EXPECT_TRUE(watch.stalled());
  EXPECT_FALSE(watch.check(260.0, true, 255.0));  // moved: over
  EXPECT_FALSE(watch.stalled());
  // Idle for want of work from 300 s; an order at 1000 s is not a stall at once, only 120 s after it.
  EXPECT_FALSE(watch.check(300.0, false, 300.0));
  EXPECT_FALSE(watch.check(1000.0, true, 300.0));
  EXPECT_FALSE(watch.check(1119.0, true, 300.0));
  EXPECT_TRUE(watch.check(1121.0, true, 300.0));
}

}  // namespace
}  // namespace warehouse_model
