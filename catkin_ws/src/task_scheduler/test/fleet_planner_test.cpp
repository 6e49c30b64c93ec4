// Joint re-plans: how many priority orders a large one tries (its budget of plans), and a request that cannot be
// planned in any order left out instead of failing everyone's.
#include "task_scheduler/fleet_planner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "task_scheduler/motion_model.h"
#include "task_scheduler/resource_model.h"
#include "task_scheduler/timed_planner.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::GraphBuilder;

/// D0 - A - B - C - D1 along y = 0, with D2 off A and D3 off C: four docks on a corridor.
GraphBuilder corridorWithDocks()
{
  GraphBuilder b;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("A", 4, 0);
  b.node("B", 10, 0);
  b.node("C", 16, 0);
  b.node("D1", 20, 0, NodeKind::Dock);
  b.node("D2", 4, 4, NodeKind::Dock);
  b.node("D3", 16, 4, NodeKind::Dock);
  b.arc("D0", "A");
  b.arc("A", "B");
  b.arc("B", "C");
  b.arc("C", "D1");
  b.arc("A", "D2");
  b.arc("C", "D3");
  return b;
}

class FleetPlannerTest : public ::testing::Test
{
protected:
  FleetPlannerTest()
    : b_(corridorWithDocks()),
      model_(b_.graph(), testing::kVehicleLength, testing::kVehicleGap),
      graph_(model_),
      motion_(model_, nullptr, b_.graph().motion()),
      planner_(motion_, 0.5, 3.0)
  {
    for (const char* dock : {"D0", "D1", "D2", "D3"})
      graph_.addVehicle(resource(dock), 0.0);
  }

  ResourceId resource(const char* node) const { return model_.nodeResource(b_.id(node)); }
  PlanRequest request(VehicleIndex v, const char* from, std::initializer_list<std::pair<const char*, double>> goals)
  {
    PlanRequest r;
    r.vehicle = v;
    r.start.node = b_.id(from);
    for (const auto& [node, dwell] : goals)
      r.goals.push_back({b_.id(node), dwell});
    return r;
  }
  std::vector<VehicleIndex> docksOwned() const
  {
    std::vector<VehicleIndex> owners(model_.resources().size(), kNoVehicle);
    VehicleIndex v = 0;
    for (const char* dock : {"D0", "D1", "D2", "D3"})
      owners[resource(dock)] = v++;
    return owners;
  }

  GraphBuilder b_;
  ResourceModel model_;
  PlanGraph graph_;
  MotionModel motion_;
  TimedPlanner planner_;
};

TEST_F(FleetPlannerTest, ALargeReplanTriesFewerOrdersWithinItsBudgetOfPlans)
{
  const FleetPlanner fleet(motion_, planner_, 6, 72, 1);
  EXPECT_EQ(fleet.ordersFor(1), 6u);
  EXPECT_EQ(fleet.ordersFor(12), 6u);
  EXPECT_EQ(fleet.ordersFor(13), 5u);
  EXPECT_EQ(fleet.ordersFor(24), 3u);
  EXPECT_EQ(fleet.ordersFor(72), 1u);
  EXPECT_EQ(fleet.ordersFor(500), 1u);                                     // at least the ranked one
  EXPECT_EQ(FleetPlanner(motion_, planner_, 6, 0, 1).ordersFor(500), 6u);  // no bound
  // One order is the ranked one: the same plan as a planner that tries only that.
  const std::vector<PlanRequest> requests{request(0, "D0", {{"B", 1.0}, {"D0", 0.0}}),
                                          request(2, "D2", {{"B", 1.0}, {"D2", 0.0}}),
                                          request(1, "D1", {{"A", 1.0}, {"D1", 0.0}})};
  const std::optional<JointPlan> budget =
    FleetPlanner(motion_, planner_, 6, 3, 1).plan(graph_, requests, docksOwned(), 0.0);
  const std::optional<JointPlan> ranked =
    FleetPlanner(motion_, planner_, 1, 0, 1).plan(graph_, requests, docksOwned(), 0.0);
  ASSERT_TRUE(budget && ranked);
  EXPECT_DOUBLE_EQ(budget->score, ranked->score);
  EXPECT_EQ(budget->graph.key(), ranked->graph.key());
}

TEST_F(FleetPlannerTest, ARequestThatCannotBePlannedInAnyOrderIsLeftOutNotEveryonesReplan)
{
  const FleetPlanner fleet(motion_, planner_, 6, 0, 1);
  // Vehicle 0's work is at vehicle 1's dock, which no other vehicle may enter: it cannot be planned, whatever the
  // order. Vehicle 2's can.
  const std::vector<PlanRequest> requests{request(0, "D0", {{"D1", 1.0}, {"D0", 0.0}}),
                                          request(2, "D2", {{"B", 1.0}, {"D2", 0.0}})};
  const std::optional<JointPlan> joint = fleet.plan(graph_, requests, docksOwned(), 0.0);
  ASSERT_TRUE(joint);
  ASSERT_EQ(joint->routes.size(), 1u);
  EXPECT_EQ(joint->routes.front().vehicle, 2u);
  EXPECT_EQ(joint->left_out, (std::vector<VehicleIndex>{0}));
  EXPECT_EQ(joint->graph.check(), "");
  // Vehicle 0 keeps its chain (its dock), vehicle 2 has its plan.
  EXPECT_EQ(joint->graph.chain(0).size(), 1u);
  EXPECT_GT(joint->graph.plannedOf(2).size(), 0u);

  // Alone, it is left out too: a plan without routes, not a failure to tell apart from a broken graph.
  const std::optional<JointPlan> alone = fleet.plan(graph_, {requests.front()}, docksOwned(), 0.0);
  ASSERT_TRUE(alone);
  EXPECT_TRUE(alone->routes.empty());
  EXPECT_EQ(alone->left_out, (std::vector<VehicleIndex>{0}));
}

TEST_F(FleetPlannerTest, RequestsThatCanAllBePlannedAreAllPlanned)
{
  const FleetPlanner fleet(motion_, planner_, 6, 0, 1);
  const std::vector<PlanRequest> requests{request(0, "D0", {{"B", 1.0}, {"D0", 0.0}}),
                                          request(2, "D2", {{"B", 1.0}, {"D2", 0.0}}),
                                          request(1, "D1", {{"A", 1.0}, {"D1", 0.0}})};
  const std::optional<JointPlan> joint = fleet.plan(graph_, requests, docksOwned(), 0.0);
  ASSERT_TRUE(joint);
  EXPECT_EQ(joint->routes.size(), 3u);
  EXPECT_TRUE(joint->left_out.empty());
  EXPECT_EQ(joint->graph.check(), "");
}

}  // namespace
}  // namespace task_scheduler
