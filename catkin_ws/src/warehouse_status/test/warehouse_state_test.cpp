#include "warehouse_status/warehouse_state.h"

#include <gtest/gtest.h>

#include "test_warehouse.h"

namespace warehouse_status
{
namespace
{
bool mentions(const std::string& warning, const std::string& word)
{
  return warning.find(word) != std::string::npos;
}

/// A state with the graph and both missions known.
WarehouseState started()
{
  WarehouseState s;
  EXPECT_EQ(s.applyGraph(testGraph(), "test"), "");
  EXPECT_EQ(s.applyMissionStatus(allPending(), 0.0), "");
  return s;
}

TEST(WarehouseStateTest, GraphMakesStationsAndTrucksOnceOnly)
{
  WarehouseState s;
  EXPECT_EQ(s.applyGraph(testGraph(), "test"), "");
  ASSERT_EQ(s.stations().size(), 2u);
  EXPECT_EQ(s.stations().at("Loading-A").pallet_type, "A");
  ASSERT_EQ(s.trucks().count("Truck-1"), 1u);
  EXPECT_EQ(s.trucks().at("Truck-1").node, 3u);
  EXPECT_TRUE(mentions(s.applyGraph(testGraph(), "other"), "already known"));
  EXPECT_EQ(s.mapName(), "test");
  EXPECT_EQ(s.rejected(), 1);
}

TEST(WarehouseStateTest, MissionStatusLearnsMissionsAndRejectsOlderOnes)
{
  WarehouseState s = started();
  EXPECT_EQ(s.missions().size(), 2u);
  EXPECT_EQ(s.palletsOrdered(), 2);
  EXPECT_EQ(s.phase(1), MissionPhase::Pending);
  EXPECT_FALSE(s.allDone());
  MissionProgress later;
  later.done = 2;
  EXPECT_EQ(s.applyMissionStatus(later, 5.0), "");
  EXPECT_TRUE(s.allDone());
  EXPECT_TRUE(mentions(s.applyMissionStatus(allPending(), 4.0), "out of order"));
  EXPECT_TRUE(s.allDone()) << "the older status must not have been applied";
}

TEST(WarehouseStateTest, PlanMakesMissionsKnownBeforeAnyStatus)
{
  WarehouseState s;
  s.applyGraph(testGraph(), "test");
  EXPECT_TRUE(mentions(s.applyPlan({}), "empty"));
  EXPECT_EQ(s.applyPlan(allPending().missions_pending), "");
  EXPECT_EQ(s.palletsOrdered(), 2);
  // A delivery of a mission whose assignment was missed still reaches its truck.
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Delivered, 1, "agv_1"), 3.0), "");
  EXPECT_EQ(s.trucks().at("Truck-1").loaded.size(), 1u);
}

TEST(WarehouseStateTest, AssignmentActivatesAndRejectsOutOfOrderAndSettled)
{
  WarehouseState s = started();
  EXPECT_EQ(s.applyAssignment({"agv_1", s.missions().at(0)}, 2.0), "");
  EXPECT_EQ(s.phase(0), MissionPhase::Active);
  EXPECT_TRUE(mentions(s.applyAssignment({"agv_1", s.missions().at(1)}, 1.0), "out of order"));
  EXPECT_EQ(s.phase(1), MissionPhase::Pending);
  EXPECT_TRUE(mentions(s.applyAssignment({"", s.missions().at(1)}, 3.0), "no vehicle"));
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 4.0), "");
  EXPECT_TRUE(mentions(s.applyAssignment({"agv_2", s.missions().at(0)}, 5.0), "already done"));
}

TEST(WarehouseStateTest, VehicleStatesMeasureDistanceOnTheGraphAndRejectOlderOnes)
{
  WarehouseState s = started();
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle), 0.0), "");
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 1, VehicleMode::Moving), 4.0), "");
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 1, VehicleMode::Waiting), 5.0), "");
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 3, VehicleMode::Moving), 9.0), "");
  EXPECT_DOUBLE_EQ(s.vehicles().at("agv_1").distance_m, 4.0);
  // Not adjacent: the shortest path between the two reported nodes.
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 4, VehicleMode::Moving), 20.0), "");
  EXPECT_DOUBLE_EQ(s.vehicles().at("agv_1").distance_m, 10.0);
  EXPECT_TRUE(mentions(s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle), 19.0), "out of order"));
  EXPECT_EQ(s.vehicles().at("agv_1").last.last_node, 4u);
  EXPECT_TRUE(mentions(s.applyVehicleState(at("", 0, VehicleMode::Idle), 30.0), "without a name"));
  // A node the graph does not have, and a reported odometer, are taken without harm.
  EXPECT_EQ(s.applyVehicleState(at("agv_1", 99, VehicleMode::Fault), 31.0), "");
  VehicleReport measured = at("agv_1", 0, VehicleMode::Idle);
  measured.distance_m = 42.0;
  EXPECT_EQ(s.applyVehicleState(measured, 32.0), "");
  EXPECT_DOUBLE_EQ(s.vehicles().at("agv_1").distance_m, 42.0);
  EXPECT_EQ(s.vehicles().at("agv_1").last.mode, VehicleMode::Idle);
}

TEST(WarehouseStateTest, PalletEventsMoveThePalletAndRejectDuplicatesAndOlderOnes)
{
  WarehouseState s = started();
  s.applyVehicleState(at("agv_1", 2, VehicleMode::Lifting), 1.0);
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Produced, 0, ""), 0.5), "");
  EXPECT_EQ(s.stations().at("Loading-A").stock(), 1);
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Picked, 0, "agv_1"), 3.0), "");
  EXPECT_EQ(s.vehicles().at("agv_1").pallet, 0);
  EXPECT_EQ(s.stations().at("Loading-A").picked, 1);
  EXPECT_EQ(s.stations().at("Loading-A").stock(), 0);
  EXPECT_EQ(s.phase(0), MissionPhase::Active);
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Picked, 0, "agv_1"), 3.5), "duplicate"));
  EXPECT_EQ(s.stations().at("Loading-A").picked, 1);
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 8.0), "");
  EXPECT_EQ(s.vehicles().at("agv_1").pallet, -1);
  EXPECT_EQ(s.phase(0), MissionPhase::Done);
  ASSERT_EQ(s.trucks().at("Truck-1").loaded.size(), 1u);
  EXPECT_EQ(s.trucks().at("Truck-1").loaded[0].pallet_type, "A");
  EXPECT_EQ(s.trucks().at("Truck-1").loaded[0].stop, 2);
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 9.0), "duplicate"));
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Undeliverable, 0, ""), 9.0), "already settled"));
  EXPECT_EQ(s.palletsDelivered(), 1);

  // Mission 1: given back twice (at different times), a repeated report and an older one rejected.
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Returned, 1, "agv_2"), 10.0), "");
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Returned, 1, "agv_2"), 10.0), "duplicate"));
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Returned, 1, "agv_2"), 12.0), "");
  EXPECT_EQ(s.phase(1), MissionPhase::Pending);
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Picked, 1, "agv_2"), 11.0), "out of order"));
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Undeliverable, 1, ""), 13.0), "");
  EXPECT_EQ(s.phase(1), MissionPhase::Undeliverable);

  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Picked, -1, "agv_1"), 14.0), "without a mission"));
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Delivered, 77, "agv_1"), 14.0), "no truck"));
  EXPECT_EQ(s.rejected(), 7);
}

TEST(WarehouseStateTest, AStrandedPalletsMissionIsPickedAnew)
{
  WarehouseState s = started();
  s.applyVehicleState(at("agv_1", 2, VehicleMode::Lifting), 0.5);
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Stranded, 0, "agv_1"), 1.0), "not on a vehicle"));
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Picked, 0, "agv_1"), 2.0), "");
  // agv_1 broke down with it: the pallet stays there, the mission is pending and picked again by agv_2.
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Stranded, 0, "agv_1"), 3.0), "");
  EXPECT_EQ(s.phase(0), MissionPhase::Pending);
  EXPECT_EQ(s.vehicles().at("agv_1").pallet, 0);
  EXPECT_TRUE(mentions(s.applyPalletEvent(pallet(PalletKind::Stranded, 0, "agv_1"), 4.0), "not on a vehicle"));
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Picked, 0, "agv_2"), 5.0), "");
  EXPECT_EQ(s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_2"), 6.0), "");
  EXPECT_EQ(s.phase(0), MissionPhase::Done);
  EXPECT_EQ(s.palletsDelivered(), 1);
  EXPECT_EQ(s.rejected(), 2);
}

TEST(WarehouseStateTest, CollisionsCountOncePerEvent)
{
  WarehouseState s = started();
  EXPECT_EQ(s.applyCollision({"agv_1", "agv_2", 1.0, 1.0}, 5.0), "");
  EXPECT_TRUE(mentions(s.applyCollision({"agv_2", "agv_1", 1.0, 1.0}, 5.0), "duplicate"));
  EXPECT_TRUE(mentions(s.applyCollision({"agv_1", "agv_2", 1.0, 1.0}, 4.0), "out of order"));
  EXPECT_EQ(s.applyCollision({"agv_1", "wall", 1.0, 1.0}, 4.0), "");
  EXPECT_TRUE(mentions(s.applyCollision({"agv_1", "", 1.0, 1.0}, 6.0), "without a name"));
  EXPECT_EQ(s.metrics().run.collisions, 2);
}

TEST(WarehouseStateTest, MetricsFollowWarehousimDefinitions)
{
  WarehouseState s = started();
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle, 0.0, 0.0), 0.0);
  s.applyVehicleState(at("agv_2", 0, VehicleMode::Idle, 0.0, 0.0), 0.0);
  s.applyAssignment({"agv_1", s.missions().at(0)}, 0.0);
  s.applyVehicleState(at("agv_1", 2, VehicleMode::Lifting, 0.0, 2.0), 5.0);
  s.applyPalletEvent(pallet(PalletKind::Picked, 0, "agv_1"), 6.0);
  s.applyVehicleState(at("agv_1", 3, VehicleMode::Lifting, 0.0, 2.0), 10.0);
  s.applyVehicleState(at("agv_2", 0, VehicleMode::Idle, 10.0, 0.0), 10.0);
  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 10.0);
  // After the last delivery: not part of the figures.
  s.applyVehicleState(at("agv_1", 1, VehicleMode::Moving, 0.0, 7.0), 12.0);

  LiveMetrics live = s.metrics();
  EXPECT_DOUBLE_EQ(live.run.time_s, 10.0);
  EXPECT_EQ(live.run.pallets, 1);
  EXPECT_EQ(live.pallets_ordered, 2);
  EXPECT_DOUBLE_EQ(live.run.distance_m, 8.0);  // dock -> Loading-A -> Truck-1
  EXPECT_DOUBLE_EQ(live.run.idle_pct, 100.0 * 10.0 / 10.0 / 2.0);
  EXPECT_DOUBLE_EQ(live.run.waiting_pct, 100.0 * 2.0 / 10.0 / 2.0);
  EXPECT_EQ(live.run.order_violations, 0);
  EXPECT_GT(live.run.lb_s, 0.0);
  EXPECT_FALSE(live.complete);

  s.applyPalletEvent(pallet(PalletKind::Delivered, 1, "agv_2"), 20.0);
  MissionProgress done;
  done.done = 2;
  s.applyMissionStatus(done, 20.0);
  live = s.metrics();
  EXPECT_EQ(live.run.pallets, 2);
  EXPECT_EQ(live.run.order_violations, 0);
  EXPECT_EQ(live.run.loading.at("Truck-1"), "B-A");  // from the door: stop 1 first
  EXPECT_TRUE(live.complete);
}

TEST(WarehouseStateTest, DeliveryOutOfLoadingOrderIsAViolation)
{
  WarehouseState s = started();
  s.applyPalletEvent(pallet(PalletKind::Delivered, 1, "agv_1"), 3.0);  // B before A
  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_2"), 4.0);
  MissionProgress done;
  done.done = 2;
  s.applyMissionStatus(done, 5.0);
  const LiveMetrics live = s.metrics();
  EXPECT_EQ(live.run.order_violations, 1);
  EXPECT_FALSE(live.complete);
}

TEST(WarehouseStateTest, NoProgressWithMissionsLeftIsOneDeadlockPerEpisode)
{
  WarehouseState s(5.0, 100.0);
  s.applyGraph(testGraph(), "test");
  s.applyMissionStatus(allPending(), 0.0);
  VehicleReport r = at("agv_1", 0, VehicleMode::Waiting);
  s.applyVehicleState(r, 0.0);
  s.applyVehicleState(r, 90.0);
  EXPECT_EQ(s.metrics().run.deadlocks, 0);
  s.applyVehicleState(r, 101.0);
  s.applyVehicleState(r, 150.0);
  EXPECT_EQ(s.metrics().run.deadlocks, 1) << "one episode counts once";
  r.moving_s = 1.0;  // it moves again
  s.applyVehicleState(r, 160.0);
  r.last_node = 1;
  s.applyVehicleState(r, 200.0);
  EXPECT_EQ(s.metrics().run.deadlocks, 1);
  s.applyVehicleState(r, 301.0);
  EXPECT_EQ(s.metrics().run.deadlocks, 2);
  EXPECT_FALSE(s.metrics().complete);
}

TEST(WarehouseStateTest, NothingKnownGivesEmptyFigures)
{
  WarehouseState s;
  const LiveMetrics live = s.metrics();
  EXPECT_EQ(live.run.pallets, 0);
  EXPECT_DOUBLE_EQ(live.run.lb_s, 0.0);
  EXPECT_FALSE(live.complete);
  EXPECT_TRUE(s.loadingSequences().empty());
}

}  // namespace
}  // namespace warehouse_status
