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

TEST(LifelongMetricsTest, TheWindowOfARunAsItsParametersGiveIt)
{
  double warmup = -1.0;
  EXPECT_EQ(settleLifelongWindow(600.0, warmup), "");
  EXPECT_DOUBLE_EQ(warmup, 100.0);  // a sixth
  warmup = 0.0;
  EXPECT_EQ(settleLifelongWindow(0.0, warmup), "");  // not lifelong
  warmup = 600.0;
  EXPECT_EQ(settleLifelongWindow(600.0, warmup).rfind("warmup_s:", 0), 0u);
  EXPECT_EQ(settleLifelongWindow(-1.0, warmup).rfind("duration_s:", 0), 0u);
  EXPECT_EQ(settleLifelongWindow(std::nan(""), warmup).rfind("duration_s:", 0), 0u);
}

TEST(LifelongMetricsTest, DeliveriesFillTheMissionsInLoadingOrder)
{
  // Truck-1: an order of two groups (an A, then an A and a B), then a later order's A; Truck-2 a B given up.
  mission_planner::MissionPlan plan;
  plan.missions = {{0, "A", "Truck-1", 2, 0}, {1, "A", "Truck-1", 1, 1}, {2, "B", "Truck-1", 1, 1},
                   {3, "A", "Truck-1", 1, 2}, {4, "B", "Truck-2", 1, 0}, {5, "B", "Truck-2", 1, 0}};
  plan.groups["Truck-1"] = {{2, {0}}, {1, {1, 2}}, {1, {3}}};
  plan.groups["Truck-2"] = {{1, {4, 5}}};
  const auto delivery = [](const std::string& truck, const std::string& type, double time)
  {
    Delivery d;
    d.truck = truck;
    d.pallet_type = type;
    d.time = time;
    return d;
  };
  const std::map<int, double> filled = deliveredByLoadingOrder(
    {delivery("Truck-1", "B", 10.0), delivery("Truck-1", "A", 20.0), delivery("Truck-1", "A", 30.0),
     delivery("Truck-2", "B", 40.0), delivery("Truck-1", "A", 50.0), delivery("Truck-1", "A", 60.0),
     delivery("Truck-3", "A", 70.0), delivery("Truck-1", "C", 80.0)},
    plan, {4});
  // The B fills its group's B (out of order, but it is that truck's one B), the As fill 0, 1 and 3 in turn, the
  // fourth A and the C find nothing; Truck-2's B fills 5, its given-up 4 stays unfilled; Truck-3 ordered nothing.
  EXPECT_EQ(filled, (std::map<int, double>{{0, 20.0}, {1, 30.0}, {2, 10.0}, {3, 50.0}, {5, 40.0}}));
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
