#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "task_scheduler/fleet_state.h"
#include "task_scheduler/invariants.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::GraphBuilder;

bool anyContains(const std::vector<std::string>& texts, const std::string& part)
{
  for (const auto& t : texts)
    if (t.find(part) != std::string::npos)
      return true;
  return false;
}

/// a - b (room for three) - c (room for one) in a row; docks Pa, Pa2 off a, Pb off b, Pc off c, one vehicle each
/// (0, 1, 2, 3).
class FleetStateTest : public ::testing::Test
{
protected:
  FleetStateTest() : model_(layout(), testing::kVehicleLength, testing::kVehicleGap), state_(model_)
  {
    for (const char* dock : {"Pa", "Pa2", "Pb", "Pc"})
      state_.addVehicle(node(dock));
  }

  const map_processing::LaneGraph& layout()
  {
    b_.node("a", 0, 0);
    b_.node("b", 6, 0);
    b_.node("c", 9, 0);
    b_.node("Pa", -2, 1, NodeKind::Dock);
    b_.node("Pa2", -2, -1, NodeKind::Dock);
    b_.node("Pb", 6, -2, NodeKind::Dock);
    b_.node("Pc", 11, 0, NodeKind::Dock);
    b_.arc("a", "b", 3);
    b_.arc("b", "c", 1);
    b_.arc("a", "Pa");
    b_.arc("a", "Pa2");
    b_.arc("b", "Pb");
    b_.arc("c", "Pc");
    return b_.graph();
  }

  void route(VehicleIndex v, std::initializer_list<const char*> names)
  {
    state_.replaceRoute(v, model_.stages(b_.path(names)).stages);
  }

  /// Grants and completes moves, unchecked, until the vehicle is at stage index k.
  void moveTo(VehicleIndex v, std::size_t k)
  {
    while (state_.stageIndex(v) < k)
    {
      state_.enterNext(v);
      state_.clearPrevious(v);
    }
  }

  /// A checked move, completed.
  void go(VehicleIndex v)
  {
    ASSERT_EQ(state_.physicalCheck(v), Verdict::Granted);
    state_.enterNext(v);
    state_.clearPrevious(v);
  }

  ResourceId node(const char* name) const { return model_.nodeResource(b_.id(name)); }
  ResourceId arc(const char* from, const char* to) const
  {
    return model_.stages(b_.path({from, to})).stages[1].resource;
  }

  GraphBuilder b_;
  ResourceModel model_;
  FleetState state_;
};

TEST_F(FleetStateTest, IdleVehiclesHoldTheirParkingOnly)
{
  ASSERT_EQ(state_.vehicleCount(), 4u);
  for (VehicleIndex v = 0; v < 4; ++v)
  {
    EXPECT_TRUE(state_.done(v));
    EXPECT_FALSE(state_.candidate(v));
    EXPECT_EQ(state_.occupancy(state_.parking(v)), 1u);
    EXPECT_EQ(state_.holders(state_.parking(v)), 1u);
    EXPECT_EQ(state_.parkingOwner(state_.parking(v)), v);
    EXPECT_EQ(state_.physicalCheck(v), Verdict::RouteDone);
  }
  EXPECT_EQ(state_.parkingOwner(node("a")), kNoVehicle);
  EXPECT_TRUE(invariantViolations(state_).empty());
}

TEST_F(FleetStateTest, PhysicalCheckSeesRoomDirectionAndTransitions)
{
  route(0, {"Pa", "a", "b", "a", "Pa"});
  route(2, {"Pb", "b", "a", "b", "Pb"});
  EXPECT_TRUE(state_.candidate(0));
  moveTo(0, 3);  // on a-b, forward
  EXPECT_EQ(state_.currentStage(0), (Stage{arc("a", "b"), Direction::Forward}));
  moveTo(2, 2);  // at b
  EXPECT_EQ(state_.physicalCheck(2), Verdict::OppositeDirection);
  EXPECT_EQ(state_.physicalCheck(0), Verdict::Occupied);
  EXPECT_EQ(state_.occupancyAgainst(arc("a", "b"), Direction::Backward), 1u);
  EXPECT_EQ(state_.occupancyAgainst(arc("a", "b"), Direction::Forward), 0u);

  state_.enterNext(0);  // unchecked: vehicles 0 and 2 on b
  EXPECT_TRUE(state_.inTransition(0));
  EXPECT_EQ(state_.trailingStage(0).resource, arc("a", "b"));
  EXPECT_EQ(state_.physicalCheck(0), Verdict::InTransition);
  EXPECT_TRUE(anyContains(invariantViolations(state_), "holds vehicles 0 and 2"));
  EXPECT_THROW(state_.enterNext(0), std::logic_error);
  state_.clearPrevious(0);
  EXPECT_THROW(state_.clearPrevious(0), std::logic_error);
  state_.setOnline(2, false);
  EXPECT_EQ(state_.physicalCheck(2), Verdict::Offline);
  EXPECT_FALSE(state_.candidate(2));
}

TEST_F(FleetStateTest, ArcQueuesAreFirstInFirstOutInBothViews)
{
  route(0, {"Pa", "a", "b", "a", "Pa"});
  route(1, {"Pa2", "a", "b", "a", "Pa2"});
  go(0);
  go(0);
  go(0);  // on a-b
  go(1);
  go(1);
  go(1);  // on a-b behind vehicle 0
  const ResourceId ab = arc("a", "b");
  EXPECT_EQ(state_.arcQueue(ab), (std::vector<VehicleIndex>{0, 1}));
  EXPECT_EQ(state_.holderQueue(ab), (std::vector<VehicleIndex>{0, 1}));
  EXPECT_EQ(state_.physicalCheck(1), Verdict::NotFront);
  EXPECT_EQ(state_.physicalCheck(0), Verdict::Granted);
  state_.enterNext(0);  // vehicle 0 enters b, its tail still on a-b
  EXPECT_EQ(state_.arcQueue(ab), (std::vector<VehicleIndex>{0, 1}));
  EXPECT_EQ(state_.holderQueue(ab), (std::vector<VehicleIndex>{1}));
  EXPECT_EQ(state_.occupancy(ab), 2u);
  EXPECT_EQ(state_.holders(ab), 1u);
  EXPECT_EQ(state_.physicalCheck(1), Verdict::NotFront);
  state_.clearPrevious(0);
  EXPECT_EQ(state_.arcQueue(ab), (std::vector<VehicleIndex>{1}));
  EXPECT_EQ(state_.physicalCheck(1), Verdict::Occupied);           // b holds vehicle 0
  EXPECT_EQ(state_.physicalCheck(0), Verdict::OppositeDirection);  // vehicle 1 still on a-b toward b
  EXPECT_TRUE(invariantViolations(state_).empty());
}

TEST_F(FleetStateTest, StepAndUnstepRestoreTheStateExactly)
{
  route(0, {"Pa", "a", "b", "a", "Pa"});
  EXPECT_THROW(route(1, {"Pa2", "a", "b", "c", "Pc"}), std::invalid_argument);  // Pc is not vehicle 1's
  route(1, {"Pa2", "a", "b", "a", "Pa2"});
  moveTo(0, 3);
  moveTo(1, 3);
  const std::string before = state_.key();
  EXPECT_FALSE(state_.canStepAlone(1));  // behind vehicle 0
  ASSERT_TRUE(state_.canStepAlone(0));
  state_.step(0);
  EXPECT_EQ(state_.holderQueue(arc("a", "b")), (std::vector<VehicleIndex>{1}));
  EXPECT_FALSE(state_.canStepAlone(1));  // b is held by vehicle 0
  EXPECT_FALSE(state_.canStepAlone(0));  // vehicle 1 comes the other way on a-b
  state_.unstep(0);
  EXPECT_EQ(state_.key(), before);
  EXPECT_TRUE(invariantViolations(state_).empty());
  // The physical view never moved.
  EXPECT_EQ(state_.arcQueue(arc("a", "b")), (std::vector<VehicleIndex>{0, 1}));
}

TEST_F(FleetStateTest, InvariantsReportForcedViolations)
{
  route(0, {"Pa", "a", "b", "c", "b", "a", "Pa"});
  route(2, {"Pb", "b", "c", "b", "Pb"});
  moveTo(0, 5);  // on b-c forward
  moveTo(2, 3);  // on b-c forward too: two on a one-vehicle arc
  auto violations = invariantViolations(state_);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_NE(violations[0].find("capacity 1"), std::string::npos) << violations[0];

  route(3, {"Pc", "c", "b", "c", "Pc"});
  moveTo(3, 3);  // on b-c backward
  violations = invariantViolations(state_);
  EXPECT_TRUE(anyContains(violations, "opposite directions")) << violations.front();
  EXPECT_TRUE(anyContains(violations, "holds 3 vehicles (0, 2 and 3)"));
}

TEST_F(FleetStateTest, InvariantsReportStrangersInParkings)
{
  route(0, {"Pa", "a", "b", "Pb", "b", "a", "Pa"});
  moveTo(0, 6);  // in Pb, vehicle 2's parking, where vehicle 2 is
  const auto violations = invariantViolations(state_);
  const std::string pb = model_.describe(node("Pb"));
  EXPECT_TRUE(anyContains(violations, pb + " holds vehicles 0 and 2"));
  EXPECT_TRUE(anyContains(violations, "parking " + pb + " of vehicle 2 is held by vehicle 0"));
}

TEST_F(FleetStateTest, AddVehicleAndReplaceRouteGuardTheirArguments)
{
  EXPECT_THROW(state_.addVehicle(node("Pa")), std::invalid_argument);  // already a parking
  EXPECT_THROW(state_.addVehicle(arc("a", "b")), std::invalid_argument);
  route(0, {"Pa", "a", "Pa"});
  moveTo(0, 2);
  EXPECT_THROW(state_.addVehicle(node("a")), std::invalid_argument);  // occupied
  EXPECT_THROW(route(1, {"Pa", "a", "Pa2"}), std::invalid_argument);  // vehicle 1 is not at Pa
  const Stage here = state_.currentStage(0);
  EXPECT_THROW(state_.replaceRoute(0, {here, here, Stage{node("Pa"), Direction::None}}), std::invalid_argument);
  EXPECT_THROW(state_.replaceRoute(0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace task_scheduler
