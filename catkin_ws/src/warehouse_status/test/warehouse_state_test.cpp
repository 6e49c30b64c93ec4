#include "warehouse_status/warehouse_state.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(WarehouseStateTest, TrucksComeLoadAndLeaveOneAfterAnother)
{
  // Truck-1's order of the run's start (missions 0, 1), then two orders accepted while running (2; 3 and 4).
  WarehouseState s;
  s.applyGraph(testGraph(), "test");
  EXPECT_EQ(s.applyPlan(allPending().missions_pending, {{"Truck-1", "truck1.xml"}}), "");
  EXPECT_EQ(s.applyOrder("Truck-1", {"late:1", 40.0, {2}}), "");
  EXPECT_EQ(s.applyOrder("Truck-1", {"late:2", 50.0, {3, 4}}), "");
  EXPECT_TRUE(mentions(s.applyOrder("Truck-1", {"late:3", 60.0, {4, 5}}), "mission 4 is already in late:2"));
  EXPECT_TRUE(mentions(s.applyOrder("", {"late:4", 60.0, {6}}), "no truck"));
  EXPECT_TRUE(mentions(s.applyOrder("Truck-1", {"late:5", 60.0, {}}), "no mission"));
  EXPECT_TRUE(mentions(s.applyOrder("Truck-1", {"late:6", std::nan(""), {7}}), "no time"));
  const TruckView& truck = s.trucks().at("Truck-1");
  ASSERT_EQ(truck.visits.size(), 3u);
  EXPECT_EQ(truck.visits[0].source, "truck1.xml");
  EXPECT_EQ(truck.visits[0].announced_s, 0.0);
  std::vector<VisitProgress> v = s.visitProgress(truck);
  EXPECT_EQ(v[0].state, VisitState::Loading);
  EXPECT_EQ(v[1].state, VisitState::Waiting);
  EXPECT_EQ(v[2].state, VisitState::Waiting);

  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 70.0);
  s.applyPalletEvent(pallet(PalletKind::Delivered, 1, "agv_1"), 90.0);
  v = s.visitProgress(truck);
  EXPECT_EQ(v[0].state, VisitState::Left);
  EXPECT_EQ(v[0].left_s, 90.0);
  EXPECT_EQ(v[0].loaded, 2);
  EXPECT_EQ(v[1].state, VisitState::Loading);  // the next truck docks
  EXPECT_EQ(v[2].state, VisitState::Waiting);
  // Its one pallet given up: it leaves without it, and the third loads.
  s.applyPalletEvent(pallet(PalletKind::Undeliverable, 2, ""), 95.0);
  v = s.visitProgress(truck);
  EXPECT_EQ(v[1].state, VisitState::Left);
  EXPECT_EQ(v[1].undeliverable, 1);
  EXPECT_EQ(v[1].left_s, 95.0);
  EXPECT_EQ(v[2].state, VisitState::Loading);
  // A plan seen again (a bag's missions, another status) adds no visit for missions in one already.
  EXPECT_EQ(s.applyPlan(allPending().missions_pending), "");
  EXPECT_EQ(s.trucks().at("Truck-1").visits.size(), 3u);
}

TEST(WarehouseStateTest, ALifelongRunEndsAtItsDurationWithItsRates)
{
  WarehouseState s;
  s.setLifelong(1000.0, 100.0);
  s.applyGraph(testGraph(), "test");
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle, 0.0, 0.0), 0.0);
  EXPECT_FALSE(s.lifelongMetrics());  // the warm-up is not over
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle, 100.0, 0.0), 100.0);
  s.applyMissionStatus(allPending(), 150.0);
  s.applyOrder("Truck-1", {"stream:1", 150.0, {0, 1}});
  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 300.0);
  s.applyPalletEvent(pallet(PalletKind::Delivered, 1, "agv_1"), 400.0);
  MissionProgress done;
  done.done = 2;
  s.applyMissionStatus(done, 400.0);
  EXPECT_TRUE(s.allDone());
  EXPECT_FALSE(s.runOver());  // every order in so far is done, but more will come
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle, 250.0, 0.0), 550.0);  // idle 150 s of the 450
  std::optional<warehouse_model::LifelongMetrics> l = s.lifelongMetrics();
  ASSERT_TRUE(l);
  EXPECT_DOUBLE_EQ(l->window_s, 450.0);
  EXPECT_DOUBLE_EQ(l->throughput_per_h, 2 * 3600.0 / 450.0);
  EXPECT_DOUBLE_EQ(l->latency_mean_s, 250.0);
  EXPECT_EQ(l->orders, 1);
  EXPECT_EQ(l->orders_open, 0);
  EXPECT_DOUBLE_EQ(l->utilisation_pct, 100.0 * 300.0 / 450.0);
  EXPECT_EQ(s.metrics().run.lb_s, 0.0);  // no makespan, no bound on it
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle, 850.0, 0.0), 990.0);
  EXPECT_FALSE(s.runOver());
  s.applyClock(1200.0);  // the simulator's clock is past the end: so is the run, even if no event came at its end
  EXPECT_TRUE(s.runOver());
  EXPECT_DOUBLE_EQ(s.lifelongMetrics()->window_s, 900.0);  // the window ends with the run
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
