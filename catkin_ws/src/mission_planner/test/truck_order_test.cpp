#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mission_planner/truck_order.h"

#ifndef MISSION_PLANNER_ORDERS
#define MISSION_PLANNER_ORDERS "orders"
#endif

namespace mission_planner
{
namespace
{
/// The error's what(), or "" if parsing succeeded.
std::string errorOf(const std::string& xml)
{
  try
  {
    parseTruckOrder(xml, "t.xml");
  }
  catch (const OrderError& e)
  {
    return e.what();
  }
  return "";
}

TEST(TruckOrderTest, ParsesStopsSortedById)
{
  const TruckOrder order = parseTruckOrder(
    "<truckOrder truck=\"Truck-2\">\n"
    "  <stop id=\"2\"><pallet type=\"A\" quantity=\"1\"/><pallet type=\"C\" quantity=\"2\"/></stop>\n"
    "  <stop id=\"1\"><pallet type=\"B\" quantity=\"1\"/></stop>\n"
    "</truckOrder>\n",
    "t.xml");
  EXPECT_EQ(order.truck, "Truck-2");
  ASSERT_EQ(order.stops.size(), 2u);
  EXPECT_EQ(order.stops[0].id, 1);
  EXPECT_EQ(order.stops[0].line, 3);
  EXPECT_EQ(order.stops[1].pallets[1].type, "C");
  EXPECT_EQ(order.stops[1].pallets[1].quantity, 2);
  EXPECT_EQ(order.stops[1].pallets[1].line, 2);
}

TEST(TruckOrderTest, EveryErrorNamesFileAndLine)
{
  const std::string head = "<truckOrder truck=\"Truck-1\">\n";
  const std::string tail = "</truckOrder>\n";
  const std::string ok_stop = "<stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop>\n";
  EXPECT_EQ(errorOf("<truckOrder truck=\"T\">\n<stop id=\"1\">\n</truckOrder>"),
            "t.xml:2: malformed XML: XML_ERROR_MISMATCHED_ELEMENT");  // tinyxml2 names the unclosed element
  EXPECT_EQ(errorOf("\n<order truck=\"T\"/>"), "t.xml:2: the root element must be <truckOrder>");
  EXPECT_EQ(errorOf("<truckOrder>\n" + ok_stop + tail), "t.xml:1: <truckOrder> needs a non-empty 'truck' attribute");
  EXPECT_EQ(errorOf(head + tail), "t.xml:1: truck Truck-1 has no stops");
  EXPECT_EQ(errorOf(head + "<stop><pallet type=\"A\" quantity=\"1\"/></stop>\n" + tail),
            "t.xml:2: <stop> needs a non-empty 'id' attribute");
  EXPECT_EQ(errorOf(head + "<stop id=\"x1\"><pallet type=\"A\" quantity=\"1\"/></stop>\n" + tail),
            "t.xml:2: <stop> attribute 'id' must be a positive integer, not 'x1'");
  EXPECT_EQ(errorOf(head + "<stop id=\"1\"/>\n" + tail), "t.xml:2: stop 1 has no pallets");
  EXPECT_EQ(errorOf(head + "<stop id=\"1\">\n<pallet quantity=\"1\"/></stop>\n" + tail),
            "t.xml:3: <pallet> needs a non-empty 'type' attribute");
  for (const char* bad : {"0", "-1", "1.5", "2x", "", " 2", "99999999999"})
    EXPECT_NE(errorOf(head + "<stop id=\"1\">\n<pallet type=\"A\" quantity=\"" + bad + "\"/></stop>\n" + tail)
                .find("t.xml:3: <pallet>"),
              std::string::npos)
      << "quantity '" << bad << "' was accepted";
  EXPECT_EQ(errorOf(head + "<stop id=\"1\">\n<box type=\"A\"/></stop>\n" + tail),
            "t.xml:3: unknown element <box> in <stop>");
  EXPECT_EQ(errorOf(head + ok_stop + "<truck/>\n" + tail), "t.xml:3: unknown element <truck> in <truckOrder>");
  EXPECT_EQ(errorOf(head + ok_stop + ok_stop + tail), "t.xml:3: duplicate stop id 1 (first at line 2)");
  EXPECT_EQ(errorOf(head + ok_stop + "<stop id=\"3\"><pallet type=\"A\" quantity=\"1\"/></stop>\n" + tail),
            "t.xml:3: stop ids must run 1..2 without gaps; stop 2 is missing");
}

TEST(TruckOrderTest, QuantitiesAreBoundedByMaxPalletsPerOrder)
{
  // Issue 13, finding 4: quantity="1000000000" was accepted, then ended in std::bad_alloc
  // (1.5 GB of missions first) without file or line.
  const std::string head = "<truckOrder truck=\"Truck-1\">\n<stop id=\"1\">\n";
  const std::string tail = "</stop>\n</truckOrder>\n";
  const std::string huge = errorOf(head + "<pallet type=\"A\" quantity=\"1000000000\"/>\n" + tail);
  EXPECT_EQ(huge.rfind("t.xml:3: quantity 1000000000 exceeds max_pallets_per_order (1000): ", 0), 0u) << huge;
  EXPECT_NE(huge.find("each a mission the planner keeps and plans"), std::string::npos) << huge;
  // The bound is on the whole order: the pallet that crosses it is named.
  const std::string many = head + "<pallet type=\"A\" quantity=\"600\"/>\n<pallet type=\"B\" quantity=\"400\"/>\n";
  EXPECT_EQ(parseTruckOrder(many + tail, "t.xml").stops[0].pallets.size(), 2u);
  EXPECT_EQ(errorOf(many + "<pallet type=\"C\" quantity=\"1\"/>\n" + tail)
              .rfind("t.xml:5: quantity 1 exceeds max_pallets_per_order (1000): Truck-1's order would have at least "
                     "1001 pallets",
                     0),
            0u);
  EXPECT_NO_THROW(parseTruckOrder(head + "<pallet type=\"A\" quantity=\"5000\"/>\n" + tail, "t.xml", 5000));
}

class ScenarioDirTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() /
           ("orders_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::filesystem::path dir_;
};

TEST_F(ScenarioDirTest, OneFilePerTruck)
{
  const std::string order =
    "<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"1\"/></stop></truckOrder>";
  write("a.xml", order);
  write("notes.txt", "not an order");
  EXPECT_EQ(readScenario(dir_.string()).size(), 1u);
  write("b.xml", order);
  try
  {
    readScenario(dir_.string());
    FAIL() << "two orders for one truck were accepted";
  }
  catch (const OrderError& e)
  {
    EXPECT_NE(std::string(e.what()).find("b.xml:1: a second order for Truck-1"), std::string::npos) << e.what();
  }
}

TEST_F(ScenarioDirTest, EmptyOrMissingDirectoryIsAnError)
{
  EXPECT_THROW(readScenario(dir_.string()), OrderError);
  EXPECT_THROW(readScenario((dir_ / "missing").string()), OrderError);
}

TEST(BundledScenariosTest, AllParse)
{
  for (const char* scenario : {"s1", "s2", "s3"})
  {
    const std::vector<TruckOrder> orders = readScenario(std::string(MISSION_PLANNER_ORDERS) + "/" + scenario);
    ASSERT_EQ(orders.size(), 2u) << scenario;
    EXPECT_EQ(orders[0].truck, "Truck-1");
    EXPECT_EQ(orders[1].truck, "Truck-2");
  }
}

}  // namespace
}  // namespace mission_planner
