// Lifelong runs: truck orders arriving all the time (mission_planner order_stream.h), taken as they come, for an
// hour of virtual time. Light load: the fleet keeps up; overload: it saturates, and stays safe and in order. On
// vmac2011 the trucks cap it: each loads its orders' groups one after another (about 80 pallets per hour for two).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "batch_fixtures.h"

namespace warehousim
{
namespace
{
struct Lifelong
{
  RunResult result;
  double ordered_per_h = 0.0;  ///< pallets ordered within the window, per hour
};

Lifelong runStream(double pallets_per_hour, unsigned seed)
{
  RunConfig config;
  selectSupervisor(config, "tpg");
  config.sim.seed = static_cast<int>(seed);
  mission_planner::StreamParams stream;
  stream.pallets_per_hour = pallets_per_hour;
  stream.duration_s = 3600.0;
  stream.seed = seed;
  config.arrivals = mission_planner::generateStream(vmac2011(), stream);
  config.duration_s = stream.duration_s;
  config.warmup_s = 600.0;
  Lifelong run;
  run.result = runBatch(vmac2011(), mission_planner::MissionPlan(), config);
  int ordered = 0;
  for (const mission_planner::TimedOrder& timed : config.arrivals)
    if (timed.at >= config.warmup_s)
      for (const mission_planner::TruckStop& stop : timed.order.stops)
        for (const mission_planner::PalletRequest& pallets : stop.pallets)
          ordered += pallets.quantity;
  run.ordered_per_h = ordered * 3600.0 / (config.duration_s - config.warmup_s);
  return run;
}

void expectSafe(const RunResult& result)
{
  expectNothingAmiss(result);
  ASSERT_TRUE(result.lifelong.has_value());
}

TEST(LifelongTest, AtALightLoadTheFleetKeepsUp)
{
  for (unsigned seed : {1u, 2u, 3u, 4u})
  {
    SCOPED_TRACE(seed);
    const Lifelong run = runStream(20.0, seed);
    expectSafe(run.result);
    const warehouse_model::LifelongMetrics& m = *run.result.lifelong;
    std::cout << "[ figures  ] 20 pallets/h, seed " << seed << ": " << warehouse_model::lifelongLine(m)
              << " (ordered in the window " << run.ordered_per_h << "/h)\n";
    EXPECT_GT(m.orders, 0);
    EXPECT_LE(m.orders_open, 3);  // the last few, still under way
    EXPECT_GE(m.throughput_per_h, 0.8 * run.ordered_per_h);
    EXPECT_GT(m.latency_mean_s, 0.0);
    EXPECT_GE(m.latency_p95_s, m.latency_mean_s);
    EXPECT_LT(m.utilisation_pct, 100.0);
  }
}

TEST(LifelongTest, OverloadedItSaturatesSafelyAndInOrder)
{
  const Lifelong light = runStream(20.0, 1);
  const Lifelong heavy = runStream(600.0, 1);
  expectSafe(heavy.result);
  const warehouse_model::LifelongMetrics& m = *heavy.result.lifelong;
  std::cout << "[ figures  ] 600 pallets/h: " << warehouse_model::lifelongLine(m) << " (ordered in the window "
            << heavy.ordered_per_h << "/h)\n";
  // More than it can carry: it delivers more than at the light load, far less than ordered, orders pile up,
  // and the vehicles are busy.
  EXPECT_GT(m.throughput_per_h, light.result.lifelong->throughput_per_h);
  EXPECT_LT(m.throughput_per_h, 0.5 * heavy.ordered_per_h);
  EXPECT_GT(m.orders_open, 10);
  EXPECT_TRUE(std::isnan(m.latency_mean_s) || m.latency_mean_s > 0.0);  // none finished, or a real latency
  EXPECT_GT(m.utilisation_pct, light.result.lifelong->utilisation_pct);
}

}  // namespace
}  // namespace warehousim
