// The lifelong order stream: its rate, its trucks and types from the map, valid orders, a seed's determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mission_planner/order_stream.h"
#include "test_maps.h"

namespace mission_planner
{
namespace
{
int pallets(const TruckOrder& order)
{
  int n = 0;
  for (const TruckStop& stop : order.stops)
    for (const PalletRequest& request : stop.pallets)
      n += request.quantity;
  return n;
}

TEST(OrderStreamTest, TheRateAndTheMapsTrucksAndTypes)
{
  StreamParams params;
  params.pallets_per_hour = 90.0;
  params.duration_s = 200 * 3600.0;  // 18000 pallets: the rate within 3 %
  const std::vector<TimedOrder> stream = generateStream(vmac2011(), params);
  int total = 0;
  std::set<std::string> trucks, types;
  double last = 0.0;
  for (const TimedOrder& timed : stream)
  {
    EXPECT_GE(timed.at, last);
    EXPECT_LT(timed.at, params.duration_s);
    last = timed.at;
    total += pallets(timed.order);
    trucks.insert(timed.order.truck);
    ASSERT_GE(timed.order.stops.size(), 1u);
    ASSERT_LE(timed.order.stops.size(), 2u);
    for (std::size_t s = 0; s < timed.order.stops.size(); ++s)
    {
      EXPECT_EQ(timed.order.stops[s].id, static_cast<int>(s + 1));
      int in_stop = 0;
      for (const PalletRequest& request : timed.order.stops[s].pallets)
      {
        types.insert(request.type);
        in_stop += request.quantity;
      }
      EXPECT_GE(in_stop, 1);
      EXPECT_LE(in_stop, 3);
    }
  }
  validateAgainstMap({stream.front().order, stream.back().order}, vmac2011());
  EXPECT_NEAR(total / 200.0, 90.0, 0.03 * 90.0);
  EXPECT_EQ(trucks, std::set<std::string>({"Truck-1", "Truck-2"}));
  EXPECT_EQ(types, std::set<std::string>({"A", "B", "C"}));
  EXPECT_EQ(stream.front().order.file.rfind("stream:1@", 0), 0u);
}

TEST(OrderStreamTest, ASeedGivesTheSameStreamAndAnotherAnother)
{
  StreamParams params;
  const std::vector<TimedOrder> a = generateStream(vmac2011(), params), b = generateStream(vmac2011(), params);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(a[i].at, b[i].at);
    EXPECT_EQ(a[i].order.truck, b[i].order.truck);
    EXPECT_EQ(pallets(a[i].order), pallets(b[i].order));
  }
  params.seed = 2;
  const std::vector<TimedOrder> c = generateStream(vmac2011(), params);
  EXPECT_TRUE(c.size() != a.size() || c.front().at != a.front().at);
}

TEST(OrderStreamTest, AnOrderAsTextParsesBackToItself)
{
  // The order_stream node sends its orders as order files' text, as a user would.
  StreamParams params;
  params.max_stops = 4;
  for (const TimedOrder& timed : generateStream(vmac2011(), params))
  {
    const TruckOrder back = parseTruckOrder(toXml(timed.order), timed.order.file);
    EXPECT_EQ(back.truck, timed.order.truck);
    ASSERT_EQ(back.stops.size(), timed.order.stops.size());
    for (std::size_t s = 0; s < back.stops.size(); ++s)
    {
      EXPECT_EQ(back.stops[s].id, timed.order.stops[s].id);
      ASSERT_EQ(back.stops[s].pallets.size(), timed.order.stops[s].pallets.size());
      for (std::size_t k = 0; k < back.stops[s].pallets.size(); ++k)
      {
        EXPECT_EQ(back.stops[s].pallets[k].type, timed.order.stops[s].pallets[k].type);
        EXPECT_EQ(back.stops[s].pallets[k].quantity, timed.order.stops[s].pallets[k].quantity);
      }
    }
  }
  // Names that need escaping in XML stay what they were.
  TruckOrder odd;
  odd.truck = "Dock <3> & \"B\"";
  odd.stops.push_back({1, {{"A&B", 2, 0}}, 0});
  const TruckOrder back = parseTruckOrder(toXml(odd), "odd");
  EXPECT_EQ(back.truck, odd.truck);
  EXPECT_EQ(back.stops.at(0).pallets.at(0).type, "A&B");
}

TEST(OrderStreamTest, ATaskStreamIssuesItsTasksStepByStep)
{
  TaskStreamParams params;
  params.tasks = 25;
  params.per_step = 2.5;  // 2 or 3 a step: 2.5 on average
  params.step_s = 3.0;
  const std::vector<TimedOrder> tasks = generateTaskStream(vmac2011(), params);
  ASSERT_EQ(tasks.size(), 25u);
  std::set<std::string> trucks, types;
  for (std::size_t k = 0; k < tasks.size(); ++k)
  {
    // Task k at step floor(k / 2.5): 0 0 0 1 1 2 2 2 3 3 ...
    EXPECT_DOUBLE_EQ(tasks[k].at, 3.0 * std::floor(k / 2.5)) << k;
    ASSERT_EQ(tasks[k].order.stops.size(), 1u);
    ASSERT_EQ(tasks[k].order.stops[0].pallets.size(), 1u);
    EXPECT_EQ(tasks[k].order.stops[0].pallets[0].quantity, 1);
    trucks.insert(tasks[k].order.truck);
    types.insert(tasks[k].order.stops[0].pallets[0].type);
  }
  EXPECT_EQ(tasks.back().at, 27.0);  // the 25th at step 9
  EXPECT_EQ(tasks[3].order.file, "task:4@1");
  EXPECT_EQ(trucks, std::set<std::string>({"Truck-1", "Truck-2"}));
  EXPECT_EQ(types, std::set<std::string>({"A", "B", "C"}));
  const std::vector<TimedOrder> again = generateTaskStream(vmac2011(), params);
  for (std::size_t k = 0; k < tasks.size(); ++k)
    EXPECT_EQ(again[k].order.truck + again[k].order.stops[0].pallets[0].type,
              tasks[k].order.truck + tasks[k].order.stops[0].pallets[0].type);
  const auto refused = [](auto change, const std::string& field)
  {
    TaskStreamParams bad;
    change(bad);
    EXPECT_EQ(bad.validate().rfind(field + ":", 0), 0u) << bad.validate();
    EXPECT_THROW(generateTaskStream(vmac2011(), bad), std::invalid_argument);
  };
  refused([](TaskStreamParams& p) { p.tasks = 0; }, "tasks");
  refused([](TaskStreamParams& p) { p.per_step = 0.0; }, "per_step");
  refused([](TaskStreamParams& p) { p.step_s = std::nan(""); }, "step_s");
}

TEST(OrderStreamTest, BadParamsAreNamed)
{
  const auto refused = [](auto change, const std::string& field)
  {
    StreamParams params;
    change(params);
    EXPECT_EQ(params.validate().rfind(field + ":", 0), 0u) << params.validate();
    EXPECT_THROW(generateStream(vmac2011(), params), std::invalid_argument);
  };
  refused([](StreamParams& p) { p.pallets_per_hour = 0.0; }, "pallets_per_hour");
  refused([](StreamParams& p) { p.pallets_per_hour = std::nan(""); }, "pallets_per_hour");
  refused([](StreamParams& p) { p.duration_s = -1.0; }, "duration_s");
  refused([](StreamParams& p) { p.max_stops = 0; }, "max_stops");
  refused([](StreamParams& p) { p.max_pallets_per_stop = 101; }, "max_pallets_per_stop");
}

}  // namespace
}  // namespace mission_planner
