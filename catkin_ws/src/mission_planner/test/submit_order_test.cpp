// Truck orders that come while the fleet runs: numbered on, loaded after the truck's earlier orders, refused as a
// whole when anything is wrong.
#include <gtest/gtest.h>

#include <map>

#include <cstdio>
#include <fstream>

#include "mission_planner/accepted_orders.h"
#include "mission_planner/mission_planner.h"
#include "test_maps.h"

namespace mission_planner
{
namespace
{
using map_processing::NodeId;

const char* const kTruck1Order = R"(<?xml version="1.0"?>
<truckOrder truck="Truck-1">
  <stop id="1"><pallet type="C" quantity="1"/></stop>
  <stop id="2"><pallet type="A" quantity="2"/></stop>
</truckOrder>)";

TEST(SubmitOrderTest, AppendedMissionsAreNumberedOnAndLoadedAfterTheTrucksEarlierOrders)
{
  MissionPlan plan = scenarioPlan("s1");
  const std::size_t before = plan.missions.size();
  const std::size_t groups_before = plan.groups.at("Truck-1").size();
  const std::vector<MissionId> added = appendMissions(plan, parseTruckOrder(kTruck1Order, "late.xml"));
  ASSERT_EQ(added.size(), 3u);
  for (std::size_t k = 0; k < added.size(); ++k)
    EXPECT_EQ(added[k], static_cast<MissionId>(before + k));
  // Stop 2 is loaded first (LIFO), both after S1's group.
  const std::vector<LoadingGroup>& groups = plan.groups.at("Truck-1");
  ASSERT_EQ(groups.size(), groups_before + 2);
  EXPECT_EQ(groups[groups_before].stop, 2);
  EXPECT_EQ(plan.missions[added[0]].pallet_type, "A");
  EXPECT_EQ(plan.missions[added[0]].group, static_cast<int>(groups_before));
  EXPECT_EQ(plan.missions[added[2]].pallet_type, "C");
  EXPECT_EQ(plan.missions[added[2]].group, static_cast<int>(groups_before + 1));
  // The files of a scenario are the same as its orders appended one after another.
  const std::vector<TruckOrder> orders = readScenario(std::string(MISSION_PLANNER_ORDERS) + "/s2");
  MissionPlan appended;
  for (const TruckOrder& order : orders)
    appendMissions(appended, order);
  const MissionPlan made = makeMissions(orders);
  ASSERT_EQ(appended.missions.size(), made.missions.size());
  for (std::size_t i = 0; i < made.missions.size(); ++i)
    EXPECT_EQ(appended.missions[i].group, made.missions[i].group);
}

TEST(SubmitOrderTest, TheBookHoldsANewOrderBackUntilTheTrucksEarlierOneIsLoaded)
{
  OrderBook book(scenarioPlan("s1"), ReleasePolicy::OnGroupDone);
  const std::vector<MissionId> first = book.plan().groups.at("Truck-1")[0].missions;
  const std::vector<MissionId> added = book.add(parseTruckOrder(kTruck1Order, "late.xml"));
  for (MissionId id : added)
  {
    EXPECT_EQ(book.state(id), MissionState::Pending);
    EXPECT_FALSE(book.mayDeliver(id));
  }
  EXPECT_FALSE(book.complete());
  for (MissionId id : first)
  {
    book.assign(id);
    book.pick(id);
    book.deliver(id);
  }
  EXPECT_TRUE(book.mayDeliver(added[0]));  // stop 2's pallets now
  EXPECT_FALSE(book.mayDeliver(added[2]));
}

/// The planner's minimal fleet (as planner_test's): every round idle vehicles are dispatched, missions picked, and
/// delivered when their truck may take them. submit_at: the round at which `late` is submitted.
std::map<std::string, std::vector<MissionId>> runWithALateOrder(const std::string& late, int submit_at,
                                                                std::vector<MissionId>* added,
                                                                std::size_t* delivered_before)
{
  const auto& graph = vmac2011();
  PlannerParams params;
  MissionPlanner planner(graph, scenarioPlan("s1"), params);
  for (NodeId d : graph.stations(map_processing::NodeKind::Dock))
    planner.updateVehicle({graph.node(d).name, d, 0.0, true});
  std::map<std::string, Dispatch> carrying;
  std::map<std::string, std::vector<MissionId>> loaded;
  for (int round = 0; round < 1000 && !planner.book().complete(); ++round)
  {
    if (round == submit_at)
    {
      *delivered_before = planner.book().count(MissionState::Delivered);
      *added = planner.submitOrder(late, "late.xml");
    }
    for (const Dispatch& d : planner.dispatch())
    {
      carrying[d.vehicle] = d;
      planner.picked(d.mission);
    }
    for (auto it = carrying.begin(); it != carrying.end();)
    {
      if (!planner.book().mayDeliver(it->second.mission))
      {
        ++it;
        continue;
      }
      planner.delivered(it->second.mission);
      loaded[planner.book().plan().missions[it->second.mission].truck].push_back(it->second.mission);
      planner.updateVehicle({it->first, it->second.output, 0.0, true});
      it = carrying.erase(it);
    }
  }
  EXPECT_TRUE(planner.book().complete());
  EXPECT_EQ(planner.book().count(MissionState::Delivered), planner.book().plan().missions.size());
  return loaded;
}

TEST(SubmitOrderTest, AnOrderSubmittedMidRunIsDeliveredInItsLoadingOrderAfterTheRest)
{
  // Before the first dispatch, and after the first and second rounds (S1 takes three here).
  for (int submit_at : {0, 1, 2})
  {
    SCOPED_TRACE(submit_at);
    std::vector<MissionId> added;
    std::size_t delivered_before = 0;
    const auto loaded = runWithALateOrder(kTruck1Order, submit_at, &added, &delivered_before);
    ASSERT_EQ(added.size(), 3u);
    if (submit_at > 0)
    {
      EXPECT_GT(delivered_before, 0u);
      EXPECT_LT(delivered_before, 12u);
    }
    const std::vector<MissionId>& truck1 = loaded.at("Truck-1");
    ASSERT_EQ(truck1.size(), 6u + 3u);
    // S1's six first, then the two A of stop 2, then the C of stop 1.
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_LT(truck1[k], added[0]);
    EXPECT_EQ(std::set<MissionId>(truck1.begin() + 6, truck1.begin() + 8), std::set<MissionId>({added[0], added[1]}));
    EXPECT_EQ(truck1[8], added[2]);
  }
}

TEST(SubmitOrderTest, ABadOrderIsRefusedWithItsReasonAndChangesNothing)
{
  const auto& graph = vmac2011();
  PlannerParams params;
  params.max_pallets_per_order = 20;
  MissionPlanner planner(graph, scenarioPlan("s1"), params);
  const std::pair<const char*, const char*> bad[] = {
    {"<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop>", "late.xml:1:"},
    {"<truckOrder truck=\"Truck-9\">\n<stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>",
     "Truck-9 is not an Unloading station"},
    {"<truckOrder truck=\"Truck-1\">\n<stop id=\"1\">\n<pallet type=\"Z\" quantity=\"1\"/></stop></truckOrder>",
     "late.xml:3: pallet type Z has no Loading station"},
    {"<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"21\"/></stop></truckOrder>",
     "late.xml:1:"},
    {"<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"0\"/></stop></truckOrder>",
     "late.xml:1:"},
    {"<truckOrder truck=\"Truck-1\"><stop id=\"2\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>",
     "late.xml:1:"},
    {"", "late.xml"},
  };
  for (const auto& [xml, reason] : bad)
  {
    SCOPED_TRACE(xml);
    try
    {
      planner.submitOrder(xml, "late.xml");
      ADD_FAILURE() << "accepted";
    }
    catch (const OrderError& e)
    {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
    EXPECT_EQ(planner.book().plan().missions.size(), 12u);
    EXPECT_EQ(planner.book().plan().groups.at("Truck-1").size(), 1u);
    EXPECT_EQ(planner.book().count(MissionState::Pending), 12u);
  }
  // A good one after the bad ones still goes in.
  EXPECT_EQ(planner.submitOrder(kTruck1Order, "late.xml").size(), 3u);
}

TEST(AcceptedOrdersTest, RecordsComeBackAsWrittenAndACutLastOneIsLeftOut)
{
  const std::string path = ::testing::TempDir() + "accepted_orders_test.txt";
  std::remove(path.c_str());
  std::string warning;
  EXPECT_TRUE(readAcceptedOrders(path, &warning).empty());  // no file yet: none
  const SubmittedOrder first{"late.xml", kTruck1Order, 117.25},
    second{"a client\nwith a newline", "order 3 4\n\n<x/>", 1.0 / 3.0};
  appendAcceptedOrder(path, first);
  appendAcceptedOrder(path, second);
  std::vector<SubmittedOrder> read = readAcceptedOrders(path, &warning);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].source, first.source);
  EXPECT_EQ(read[0].xml, first.xml);
  EXPECT_EQ(read[1].source, second.source);
  EXPECT_EQ(read[1].xml, second.xml);
  EXPECT_EQ(read[0].accepted_s, first.accepted_s);
  EXPECT_EQ(read[1].accepted_s, second.accepted_s);  // to the last bit
  EXPECT_TRUE(warning.empty());
  // Died while writing the third: the two before it stay.
  {
    std::ofstream out(path, std::ios::app);
    out << "order 8 500\nlate.xml<truckOr";
  }
  read = readAcceptedOrders(path, &warning);
  EXPECT_EQ(read.size(), 2u);
  EXPECT_NE(warning.find("cut short"), std::string::npos) << warning;
  // A record without its time (as the first planners wrote them) reads with 0.
  {
    std::ofstream out(path, std::ios::trunc);
    out << "order 1 2\nabc\n";
  }
  read = readAcceptedOrders(path, &warning);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].xml, "bc");
  EXPECT_EQ(read[0].accepted_s, 0.0);
  // Not a record at all: an error naming the file and the byte.
  for (const char* garbage : {"hello\n", "order 1 2 x\nabcd\n", "order -1 2\nabcd\n", "order 1 2 3 4\nabcd\n"})
  {
    {
      std::ofstream out(path, std::ios::trunc);
      out << garbage;
    }
    try
    {
      readAcceptedOrders(path, &warning);
      ADD_FAILURE() << "read " << garbage;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(path + ": not a record of accepted orders at byte 0"), std::string::npos)
        << e.what();
    }
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mission_planner
