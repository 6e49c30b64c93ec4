// Randomised stress: random mission sets on the VMAC 2011 map and on generated grids and rings, driven in random
// orders (mission_stress.h), must finish without a deadlock or a broken invariant: 10,000 mission sets in all
// (TASK_SCHEDULER_STRESS_SETS), 40 % on the map, 60 % on generated layouts; a quarter of them with vehicles resting
// at the trucks (tpg+rests). bench/supervisor_stress.cpp runs more, for soaking.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "mission_stress.h"

#ifndef TASK_SCHEDULER_MAPS
#define TASK_SCHEDULER_MAPS "/work/main/maps"
#endif
#ifndef TASK_SCHEDULER_STRESS_SETS
#define TASK_SCHEDULER_STRESS_SETS 10000
#endif

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;

constexpr std::size_t kMapSets = TASK_SCHEDULER_STRESS_SETS * 2 / 5;
constexpr std::size_t kGeneratedSets = TASK_SCHEDULER_STRESS_SETS - kMapSets;

TEST(StressTest, Vmac2011MissionSets)
{
  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(TASK_SCHEDULER_MAPS) + "/vmac2011.mif"), map_processing::GraphParams());
  const ResourceModel model(graph, testing::kVehicleLength, testing::kVehicleGap);
  testing::StressLayout layout;
  layout.model = &model;
  layout.docks = graph.stations(NodeKind::Dock);
  layout.inputs = graph.stations(NodeKind::Loading);
  layout.outputs = graph.stations(NodeKind::Unloading);
  ASSERT_EQ(layout.docks.size(), 4u);
  testing::StressStats stats;
  testing::runLayoutSets(layout, 4, kMapSets, 2011, stats);
  std::printf("%s\n", testing::summary("vmac2011", stats).c_str());
  EXPECT_EQ(stats.deadlocks, 0u) << stats.first_failure;
  EXPECT_EQ(stats.invariant_breaks, 0u) << stats.first_failure;
  EXPECT_EQ(stats.mission_sets, kMapSets);
  EXPECT_GT(stats.audits, 0u);
  EXPECT_GT(stats.rests, 0u);
  EXPECT_GT(stats.moved_on, 0u);
  EXPECT_EQ(stats.missed_grants, 0u) << stats.first_failure;
}

TEST(StressTest, GeneratedGridAndRingMissionSets)
{
  testing::StressStats stats;
  testing::runGeneratedSets(kGeneratedSets, 42, stats);
  std::printf("%s\n", testing::summary("grids_and_rings", stats).c_str());
  EXPECT_EQ(stats.deadlocks, 0u) << stats.first_failure;
  EXPECT_EQ(stats.invariant_breaks, 0u) << stats.first_failure;
  EXPECT_EQ(stats.mission_sets, kGeneratedSets);
  EXPECT_GT(stats.audits, 0u);
  EXPECT_GT(stats.rests, 0u);
  EXPECT_GT(stats.moved_on, 0u);
  EXPECT_EQ(stats.missed_grants, 0u) << stats.first_failure;
}

}  // namespace
}  // namespace task_scheduler
