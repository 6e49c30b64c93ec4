#include <gtest/gtest.h>

#include <map_processing/lane_graph.h>

#include "mission_planner/mission.h"

#ifndef MISSION_PLANNER_ORDERS
#define MISSION_PLANNER_ORDERS "orders"
#endif

namespace mission_planner
{
namespace
{
MissionPlan scenario(const std::string& name)
{
  return makeMissions(readScenario(std::string(MISSION_PLANNER_ORDERS) + "/" + name));
}

TEST(MissionTest, TableTwoScenariosExactly)
{
  const MissionPlan s1 = scenario("s1");
  EXPECT_EQ(s1.missions.size(), 12u);
  EXPECT_EQ(loadingGroupsLine(s1, "Truck-1"), "Truck-1: [A A B B B C]");
  EXPECT_EQ(loadingGroupsLine(s1, "Truck-2"), "Truck-2: [A A A B C C]");
  const MissionPlan s2 = scenario("s2");
  EXPECT_EQ(s2.missions.size(), 12u);
  EXPECT_EQ(loadingGroupsLine(s2, "Truck-1"), "Truck-1: [A A B B B C]");
  EXPECT_EQ(loadingGroupsLine(s2, "Truck-2"), "Truck-2: [A] [A C C] [A B]");
  const MissionPlan s3 = scenario("s3");
  EXPECT_EQ(s3.missions.size(), 12u);
  EXPECT_EQ(loadingGroupsLine(s3, "Truck-1"), "Truck-1: [B] [A B] [A B C]");
  EXPECT_EQ(loadingGroupsLine(s3, "Truck-2"), "Truck-2: [A] [A C C] [A B]");
}

TEST(MissionTest, GroupsRunLastStopFirst)
{
  const MissionPlan s2 = scenario("s2");
  const std::vector<LoadingGroup>& groups = s2.groups.at("Truck-2");
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].stop, 3);
  EXPECT_EQ(groups[2].stop, 1);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (MissionId id : groups[g].missions)
    {
      EXPECT_EQ(s2.missions[id].group, static_cast<int>(g));
      EXPECT_EQ(s2.missions[id].stop, groups[g].stop);
      EXPECT_EQ(s2.missions[id].truck, "Truck-2");
    }
  for (std::size_t k = 0; k < s2.missions.size(); ++k)
    EXPECT_EQ(s2.missions[k].id, static_cast<MissionId>(k));
}

map_processing::LaneGraph stationsGraph()
{
  using map_processing::NodeKind;
  map_processing::LaneGraph graph;
  graph.addNode({0, 0}, NodeKind::Loading, "Loading-A", "A");
  graph.addNode({1, 0}, NodeKind::Unloading, "Truck-1");
  graph.addNode({2, 0}, NodeKind::Dock, "Dock-1");
  return graph;
}

TEST(MissionTest, ValidationAgainstTheMap)
{
  const auto orders = [](const std::string& truck, const std::string& type)
  {
    return std::vector<TruckOrder>{parseTruckOrder("<truckOrder truck=\"" + truck +
                                                     "\">\n<stop id=\"1\">\n<pallet type=\"" + type +
                                                     "\" quantity=\"1\"/></stop></truckOrder>",
                                                   "o.xml")};
  };
  EXPECT_NO_THROW(validateAgainstMap(orders("Truck-1", "A"), stationsGraph()));
  try
  {
    validateAgainstMap(orders("Truck-9", "A"), stationsGraph());
    FAIL();
  }
  catch (const OrderError& e)
  {
    EXPECT_STREQ(e.what(), "o.xml:1: Truck-9 is not an Unloading station of the map");
  }
  EXPECT_THROW(validateAgainstMap(orders("Dock-1", "A"), stationsGraph()), OrderError);
  try
  {
    validateAgainstMap(orders("Truck-1", "Z"), stationsGraph());
    FAIL();
  }
  catch (const OrderError& e)
  {
    EXPECT_STREQ(e.what(), "o.xml:3: pallet type Z has no Loading station in the map (e.g. Loading-Z)");
  }
}

}  // namespace
}  // namespace mission_planner
