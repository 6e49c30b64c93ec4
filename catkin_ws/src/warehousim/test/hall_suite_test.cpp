// The generated-hall suite (issue 15): the halls maps/generate.py makes for a fixed list of seeds, and the
// sample halls in maps/, each with every property of warehousim/hall_check.h: the lanes build, connect and
// keep clear of walls, every station is reachable, and batch runs of the hall's orders deliver every pallet
// in loading order with no deadlock and no collision, with every supervisor and several fleet sizes.
// `make bench` runs 300 halls (bench/hall_bench.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "generated_halls.h"
#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "mission_planner/mission.h"
#include "mission_planner/truck_order.h"
#include "warehousim/batch_run.h"

#ifndef WAREHOUSIM_ORDERS
#define WAREHOUSIM_ORDERS "orders"
#endif

namespace warehousim
{
namespace
{
std::string allProblems(const HallCheck& check)
{
  std::string text;
  for (const std::string& problem : check.problems)
    text += "\n  " + problem;
  return text;
}

HallCheckOptions everySupervisor()
{
  HallCheckOptions options;
  options.supervisors = testing::hallSupervisors();
  return options;
}

TEST(HallSuiteTest, GeneratedHallsHaveEveryProperty)
{
  testing::ScratchDir scratch("hall_suite");
  int cross_docks = 0;
  for (int seed = 1; seed <= 32; ++seed)
  {
    const std::filesystem::path dir = scratch.path() / std::to_string(seed);
    testing::generateHall(seed, dir);
    const HallCheck check = checkHall((dir / "hall.mif").string(), (dir / "orders").string(), everySupervisor());
    EXPECT_TRUE(check.built) << "seed " << seed << allProblems(check);
    EXPECT_TRUE(check.delivered()) << "seed " << seed << allProblems(check);
    EXPECT_TRUE(check.problems.empty()) << "seed " << seed << allProblems(check);
    // One vehicle and one per dock, with each supervisor.
    for (std::size_t n : {std::size_t{1}, check.docks})
      EXPECT_EQ(std::count_if(check.runs.begin(), check.runs.end(), [n](const HallRun& r) { return r.vehicles == n; }),
                static_cast<std::ptrdiff_t>(testing::hallSupervisors().size()))
        << "seed " << seed << " with " << n;
    // Reported, and with docks and stations on spurs of their own, yes at both levels.
    EXPECT_EQ(check.well_formed, "well_formed=yes") << "seed " << seed;
    EXPECT_EQ(check.resources_well_formed, "well_formed=yes") << "seed " << seed;
    std::ifstream mid(dir / "hall.mid");
    const std::string text((std::istreambuf_iterator<char>(mid)), std::istreambuf_iterator<char>());
    cross_docks += text.find("\"Obstacle\",\"rack") == std::string::npos ? 1 : 0;
  }
  EXPECT_GT(cross_docks, 0) << "no cross-dock among the seeds";
}

TEST(HallSuiteTest, WithEurPalletsGeneratedHallsDeliverOrSayTheLoadDoesNotFit)
{
  // 1.2 x 0.8 m pallets on every vehicle, in halls whose trucks and loading stations leave room to turn with one
  // (generate.py --pallet): the lanes, the scheduler's spacing and holds and the simulator's footprints all grow. A
  // hall either still has every property (0 collisions with the loaded footprints), or refuses to start with the
  // reason naming the load (an aisle too narrow for it).
  testing::ScratchDir scratch("hall_suite_pallets");
  HallCheckOptions options;
  options.supervisors = {"tpg", "banker"};
  options.load_length = 1.2;
  options.load_width = 0.8;
  int built = 0;
  for (int seed = 1; seed <= 16; ++seed)
  {
    const std::filesystem::path dir = scratch.path() / std::to_string(seed);
    testing::generateHall(seed, dir, true);
    const HallCheck check = checkHall((dir / "hall.mif").string(), (dir / "orders").string(), options);
    if (!check.built)
    {
      ASSERT_FALSE(check.problems.empty());
      EXPECT_NE(check.problems[0].find("too tight for the load"), std::string::npos)
        << "seed " << seed << allProblems(check);
      continue;
    }
    ++built;
    EXPECT_TRUE(check.delivered()) << "seed " << seed << allProblems(check);
    EXPECT_TRUE(check.problems.empty()) << "seed " << seed << allProblems(check);
  }
  EXPECT_GE(built, 12) << "the load fits too few of the generated halls";
}

TEST(HallSuiteTest, WithEurPalletsTheSampleHallsDeliverOrAreRefusedWithTheReason)
{
  HallCheckOptions options = everySupervisor();
  options.load_length = 1.2;
  options.load_width = 0.8;
  for (const char* hall : {"vmac2011", "two_rooms"})
  {
    const std::string orders = std::string(hall) == "vmac2011" ? "s1" : hall;
    const HallCheck check =
      checkHall(std::string(WAREHOUSIM_MAPS "/") + hall + ".mif", WAREHOUSIM_ORDERS "/" + orders, options);
    EXPECT_TRUE(check.delivered()) << hall << allProblems(check);
    EXPECT_TRUE(check.problems.empty()) << hall << allProblems(check);
  }
  // Made for the bare vehicle: trucks and loading stations 0.6 m from walls, where a loaded vehicle's corners
  // (0.72 m round it) would sweep the wall. Refused when the lanes are built, naming the station and how much room
  // is missing, not run into the wall.
  for (const auto& [hall, station] : {std::pair{"dock_row", "Truck-1"}, std::pair{"cross_dock", "Loading-A"}})
  {
    const HallCheck check =
      checkHall(std::string(WAREHOUSIM_MAPS "/") + hall + ".mif", std::string(WAREHOUSIM_ORDERS "/") + hall, options);
    EXPECT_FALSE(check.built) << hall;
    ASSERT_FALSE(check.problems.empty()) << hall;
    EXPECT_NE(check.problems[0].find(std::string("station ") + station + " is too close"), std::string::npos)
      << check.problems[0];
    EXPECT_NE(check.problems[0].find("too tight for the load"), std::string::npos) << check.problems[0];
  }
}

TEST(HallSuiteTest, TheDockRowOfIssue15StartsAndDeliversWithAnyFleet)
{
  // 48 x 30 m of rack rows with 4 m aisles, six docks 2 m apart along a wall on 0.8 m spurs.
  HallCheckOptions options = everySupervisor();
  options.vehicles = {1, 2, 3, 4, 5, 6};
  const HallCheck check = checkHall(WAREHOUSIM_MAPS "/dock_row.mif", WAREHOUSIM_ORDERS "/dock_row", options);
  ASSERT_TRUE(check.built) << allProblems(check);
  EXPECT_EQ(check.docks, 6u);
  EXPECT_TRUE(check.delivered()) << allProblems(check);
  EXPECT_TRUE(check.problems.empty()) << allProblems(check);
  EXPECT_EQ(check.runs.size(), 6 * testing::hallSupervisors().size());
  EXPECT_TRUE(check.notes.empty()) << check.notes.front();
  EXPECT_EQ(check.resources_well_formed, "well_formed=yes");
}

TEST(HallSuiteTest, TheCrossDockDelivers)
{
  const HallCheck check =
    checkHall(WAREHOUSIM_MAPS "/cross_dock.mif", WAREHOUSIM_ORDERS "/cross_dock", everySupervisor());
  EXPECT_TRUE(check.delivered()) << allProblems(check);
  EXPECT_TRUE(check.problems.empty()) << allProblems(check);
}

TEST(HallSuiteTest, OnTwoRoomsFourVehiclesTakeAtMostSevenTenthsOfTwo)
{
  // Issue 15: two 20 x 20 m rooms joined by a corridor, on the default network (a star of approaches through
  // one hub per room) and with open-area roadmaps (a lattice in each room): extra vehicles must add throughput.
  const mission_planner::MissionPlan plan =
    mission_planner::makeMissions(mission_planner::readScenario(WAREHOUSIM_ORDERS "/two_rooms"));
  for (const bool roadmaps : {false, true})
  {
    map_processing::GraphParams lanes;
    lanes.open_area_roadmaps = roadmaps;
    const map_processing::LaneGraph graph =
      map_processing::buildLaneGraph(map_processing::readFloorplan(WAREHOUSIM_MAPS "/two_rooms.mif"), lanes);
    double time[5] = {};
    for (const std::size_t vehicles : {2u, 4u})
    {
      RunConfig config;
      config.vehicles = vehicles;
      selectSupervisor(config, "tpg");
      const RunResult result = runBatch(graph, plan, config);
      ASSERT_TRUE(result.complete) << vehicles << " vehicles, roadmaps " << roadmaps;
      EXPECT_EQ(result.metrics.pallets, 12);
      EXPECT_EQ(result.metrics.deadlocks + result.metrics.collisions + result.metrics.order_violations, 0);
      time[vehicles] = result.metrics.time_s;
    }
    std::cout << "[two_rooms] roadmaps " << roadmaps << ": 2 vehicles " << time[2] << " s, 4 vehicles " << time[4]
              << " s, ratio " << time[4] / time[2] << "\n";
    EXPECT_LE(time[4], 0.7 * time[2]) << "roadmaps " << roadmaps;
  }
}

TEST(HallSuiteTest, TheCheckFindsAHallThatCannotWork)
{
  // Two docks 0.5 m apart beside a short lane: they share a resource, so the second vehicle cannot even
  // start; the check says so rather than pass.
  testing::ScratchDir scratch("hall_suite_bad");
  const std::filesystem::path dir = scratch.path();
  std::ofstream(dir / "bad.mif") << "Version 300\nCharset \"Neutral\"\nDelimiter \",\"\n"
                                    "CoordSys NonEarth Units \"m\" Bounds (-1, -1) (21, 11)\nColumns 2\n"
                                    "  Role Char(16)\n  Name Char(32)\nData\n"
                                    "Region 1\n  4\n0 0\n20 0\n20 3\n0 3\n"
                                    "Point 2 0.8\nPoint 2.5 0.8\nPoint 18 1.5\nPoint 10 2.4\n";
  std::ofstream(dir / "bad.mid") << "\"Room\",\"Hall\"\n\"Dock\",\"Dock-1\"\n\"Dock\",\"Dock-2\"\n"
                                    "\"Unloading\",\"Truck-1\"\n\"Loading\",\"Loading-A\"\n";
  std::filesystem::create_directories(dir / "orders");
  std::ofstream(dir / "orders" / "truck1.xml")
    << "<?xml version=\"1.0\"?>\n<truckOrder truck=\"Truck-1\"><stop id=\"1\"><pallet type=\"A\" quantity=\"2\"/>"
       "</stop></truckOrder>\n";
  HallCheckOptions options;
  options.supervisors = {"banker"};
  options.vehicles = {2};
  const HallCheck check = checkHall((dir / "bad.mif").string(), (dir / "orders").string(), options);
  ASSERT_TRUE(check.built) << allProblems(check);
  EXPECT_FALSE(check.delivered());
  EXPECT_FALSE(check.problems.empty());
  EXPECT_FALSE(check.notes.empty());
  EXPECT_NE(check.resources_well_formed, "well_formed=yes");
  // A hall that does not build is a problem too, not an exception.
  const HallCheck missing = checkHall((dir / "none.mif").string(), (dir / "orders").string(), options);
  EXPECT_FALSE(missing.built);
  ASSERT_EQ(missing.problems.size(), 1u);
  EXPECT_NE(missing.problems.front().find("does not build"), std::string::npos);
}

}  // namespace
}  // namespace warehousim
