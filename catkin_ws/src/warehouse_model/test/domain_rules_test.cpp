// The lift rules, each truck's loading order and the timing model's validation, by hand.
#include <gtest/gtest.h>
#include <mission_planner/truck_order.h>

#include <algorithm>
#include <cmath>

#include "warehouse_model/lift_rules.h"
#include "warehouse_model/loading_order.h"
#include "warehouse_model/timing_model.h"

namespace warehouse_model
{
namespace
{
/// Truck-1 loads stop 2 (A, B) first, then stop 1 (C); Truck-2 one A.
mission_planner::MissionPlan orders()
{
  return mission_planner::makeMissions(
    {mission_planner::parseTruckOrder("<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"C\" quantity=\"1\"/>"
                                      "</stop><stop id=\"2\"><pallet type=\"A\" quantity=\"1\"/><pallet type=\"B\" "
                                      "quantity=\"1\"/></stop></truckOrder>",
                                      "t1.xml"),
     mission_planner::parseTruckOrder(
       "<truckOrder truck=\"Truck-2\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>",
       "t2.xml")});
}

mission_planner::MissionId missionOf(const mission_planner::MissionPlan& plan, const std::string& truck,
                                     const std::string& type)
{
  for (const mission_planner::Mission& m : plan.missions)
    if (m.truck == truck && m.pallet_type == type)
      return m.id;
  ADD_FAILURE() << "no mission " << truck << " " << type;
  return 0;
}

TEST(LiftRulesTest, EachRefusalHasItsReason)
{
  EXPECT_EQ(liftRefusal(true, false, true), "");
  EXPECT_EQ(liftRefusal(true, true, true), "already carrying a pallet");
  EXPECT_EQ(liftRefusal(true, false, false), "no pallet here");
  EXPECT_EQ(liftRefusal(false, true, true), "");
  EXPECT_EQ(liftRefusal(false, false, true), "not carrying a pallet");
  EXPECT_EQ(liftRefusal(false, true, false), "not at a truck");
}

TEST(LoadingOrderTest, GroupsInOrderPalletsOfAGroupInAnyOrder)
{
  LoadingOrder order(orders());
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::OutOfOrder) << "stop 1 is loaded last";
  EXPECT_EQ(order.deliver("Truck-1", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "B"), LoadingOrder::Verdict::OutOfOrder) << "one B was ordered";
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::OutOfOrder) << "all loaded";
  EXPECT_EQ(order.deliver("Truck-2", "A"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-9", "A"), LoadingOrder::Verdict::NotOrdered);
}

TEST(LoadingOrderTest, InAnyOrderOnlyWhatWasNotOrderedIsRefused)
{
  LoadingOrder order(orders(), false);
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::Taken) << "stop 1 first is fine";
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::NotOrdered) << "one C was ordered";
  EXPECT_EQ(order.deliver("Truck-1", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::Taken);
  const std::vector<LoadingOrder::Missing> missing = order.missing();  // one vector: begin and end of the same
  EXPECT_TRUE(std::none_of(missing.begin(), missing.end(),
                           [](const LoadingOrder::Missing& m) { return m.truck == "Truck-1" && m.count > 0; }));
  EXPECT_EQ(order.deliver("Truck-9", "A"), LoadingOrder::Verdict::NotOrdered);
}

TEST(LoadingOrderTest, AMissionGivenUpCountsAsLoadedOnce)
{
  const mission_planner::MissionPlan plan = orders();
  LoadingOrder order(plan);
  order.giveUp(missionOf(plan, "Truck-1", "A"));
  order.giveUp(missionOf(plan, "Truck-1", "A"));  // twice: still one pallet
  order.giveUp(12345);                            // not of the orders
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::OutOfOrder) << "the A is no longer expected";
  EXPECT_EQ(order.deliver("Truck-1", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::Taken) << "the A's group is done without it";
  ASSERT_EQ(order.missing().size(), 1u);
  EXPECT_EQ(order.missing()[0].truck, "Truck-2");
  EXPECT_EQ(order.missing()[0].pallet_type, "A");
  EXPECT_EQ(order.missing()[0].count, 1);
}

TEST(LoadingOrderTest, AnOrderAddedWhileRunningIsExpectedAfterTheTrucksEarlierOnes)
{
  mission_planner::MissionPlan plan = orders();
  LoadingOrder order(plan);
  EXPECT_EQ(order.deliver("Truck-2", "A"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-2", "B"), LoadingOrder::Verdict::OutOfOrder) << "not ordered yet";
  const std::vector<mission_planner::MissionId> added = mission_planner::appendMissions(
    plan, mission_planner::parseTruckOrder(
            "<truckOrder truck=\"Truck-2\"><stop id=\"1\"><pallet type=\"B\" quantity=\"2\"/></stop></truckOrder>",
            "late.xml"));
  order.extend(plan);
  order.extend(plan);  // twice: the same groups, not twice as many
  EXPECT_EQ(order.deliver("Truck-2", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-2", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-2", "B"), LoadingOrder::Verdict::OutOfOrder);
  // Truck-1's new group waits behind its first order's.
  mission_planner::appendMissions(
    plan, mission_planner::parseTruckOrder(
            "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>",
            "late1.xml"));
  order.extend(plan);
  EXPECT_EQ(order.deliver("Truck-1", "B"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::OutOfOrder) << "stop 1's C comes first";
  EXPECT_EQ(order.deliver("Truck-1", "C"), LoadingOrder::Verdict::Taken);
  EXPECT_EQ(order.deliver("Truck-1", "A"), LoadingOrder::Verdict::Taken);
  order.giveUp(added[0]);  // given up after delivery: changes nothing
  EXPECT_TRUE(order.missing().empty());
}

TEST(LoadingOrderTest, VerdictsAreDescribedWithTruckTypeAndVehicle)
{
  EXPECT_EQ(describe(LoadingOrder::Verdict::NotOrdered, "Truck-9", "A", 0), "Truck-9 ordered nothing but got a A");
  EXPECT_EQ(describe(LoadingOrder::Verdict::OutOfOrder, "Truck-1", "C", 1),
            "Truck-1 got a C from agv_2 out of its loading order");
  EXPECT_EQ(describe(LoadingOrder::Verdict::Taken, "Truck-1", "C", 1), "");
}

TEST(TimingModelTest, InvalidFieldsAreNamed)
{
  EXPECT_EQ(TimingModel().validate(), "");
  const auto rejected = [](auto change, const std::string& field)
  {
    TimingModel t;
    change(t);
    const std::string error = t.validate();
    EXPECT_EQ(error.rfind(field + ":", 0), 0u) << "expected an error naming " << field << ", got '" << error << "'";
  };
  rejected([](TimingModel& t) { t.vehicle.speed = 0.0; }, "vehicle_speed");
  rejected([](TimingModel& t) { t.vehicle.yaw_rate = -1.0; }, "vehicle_yaw_rate");
  rejected([](TimingModel& t) { t.vehicle.speed = INFINITY; }, "vehicle_speed");
  rejected([](TimingModel& t) { t.vehicle.lift_up_s = -1.0; }, "lift_up_s");
  rejected([](TimingModel& t) { t.vehicle.lift_down_s = std::nan(""); }, "lift_down_s");
  rejected([](TimingModel& t) { t.production_delay_s = -0.1; }, "production_delay_s");
}

}  // namespace
}  // namespace warehouse_model
