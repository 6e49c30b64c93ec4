// The temporal plan graph: the order of visits per resource, what a grant waits for, commits that keep it acyclic
// with nothing after a parked vehicle, predictions, and letting a vehicle go ahead of late ones.
#include "task_scheduler/plan_graph.h"

#include <gtest/gtest.h>

#include "task_scheduler/fleet_state.h"
#include "task_scheduler/resource_model.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::GraphBuilder;

/// D0 - A - B - D1: a single-lane corridor A-B (arc capacity 2) between two docks.
GraphBuilder corridor()
{
  GraphBuilder b;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("A", 3, 0);
  b.node("B", 9, 0);
  b.node("D1", 12, 0, NodeKind::Dock);
  b.arc("D0", "A");
  b.arc("A", "B", 2);
  b.arc("B", "D1");
  return b;
}

/// The plan graph and fleet state of a layout, kept in step as the supervisor keeps them.
class Fleet
{
public:
  explicit Fleet(const GraphBuilder& b)
    : builder_(b), model_(b.graph(), testing::kVehicleLength, testing::kVehicleGap), state_(model_), graph_(model_)
  {
  }

  VehicleIndex add(const std::string& dock)
  {
    const VehicleIndex v = state_.addVehicle(model_.nodeResource(builder_.id(dock)));
    graph_.addVehicle(state_.parking(v), 0.0);
    return v;
  }
  std::vector<Stage> route(std::initializer_list<const char*> names) const
  {
    return model_.stages(builder_.path(names)).stages;
  }
  /// Replaces v's route (from its current stage) and commits the stages after it at the ends of their queues.
  bool commitLast(VehicleIndex v, std::vector<Stage> stages)
  {
    state_.replaceRoute(v, stages);
    return graph_.commitLast(v, {stages.begin() + 1, stages.end()});
  }
  /// The same, placed by planned entry times 1, 2, ... from start.
  bool commitByTime(VehicleIndex v, std::vector<Stage> stages, double start)
  {
    std::vector<PlannedStage> planned;
    for (std::size_t i = 1; i < stages.size(); ++i)
      planned.push_back({stages[i], {1.0, 0.0}, start + static_cast<double>(i), false, kNoVisit});
    const PlanGraph::Prediction predicted = graph_.predict(0.0);
    const FleetState::RouteMark mark = state_.routeMark(v);
    state_.replaceRoute(v, stages);
    if (graph_.commit(v, planned, predicted))
      return true;
    state_.restoreRoute(v, mark);
    return false;
  }
  /// The same with a timing per stage after the first (the rest untimed), entries 10 s apart from start.
  bool commitTimed(VehicleIndex v, std::vector<Stage> stages, double start, const std::vector<VisitTiming>& timings)
  {
    std::vector<PlannedStage> planned;
    for (std::size_t i = 1; i < stages.size(); ++i)
      planned.push_back({stages[i], i - 1 < timings.size() ? timings[i - 1] : VisitTiming{},
                         start + 10.0 * static_cast<double>(i), false, kNoVisit});
    const PlanGraph::Prediction predicted = graph_.predict(0.0);
    state_.replaceRoute(v, stages);
    return graph_.commit(v, planned, predicted);
  }
  /// The grant rule of tpg: room, and the order.
  Verdict request(VehicleIndex v)
  {
    const Verdict physical = state_.physicalCheck(v);
    return physical != Verdict::Granted ? physical : graph_.orderCheck(v);
  }
  void enter(VehicleIndex v)
  {
    ASSERT_EQ(request(v), Verdict::Granted);
    state_.enterNext(v);
    graph_.entered(v, 0.0);
  }
  void leave(VehicleIndex v)
  {
    state_.clearPrevious(v);
    graph_.left(v);
  }
  /// Enter then leave: one whole step.
  void step(VehicleIndex v)
  {
    enter(v);
    leave(v);
  }

  const ResourceModel& model() const { return model_; }
  FleetState& state() { return state_; }
  PlanGraph& graph() { return graph_; }
  ResourceId resourceOf(const char* node) const { return model_.nodeResource(builder_.id(node)); }

private:
  GraphBuilder builder_;
  ResourceModel model_;
  FleetState state_;
  PlanGraph graph_;
};

TEST(PlanGraphTest, AVehicleEntersANodeOnlyAfterTheVisitsOrderedBeforeItHaveLeft)
{
  GraphBuilder b = corridor();
  b.node("S", 6, 3, NodeKind::Loading);
  b.arc("A", "S");
  Fleet f(b);
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  // Both go to S through A; u is ordered first at A, twice (there and back).
  ASSERT_TRUE(f.commitLast(u, f.route({"D0", "A", "S", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(w, f.route({"D1", "B", "A", "S", "A", "B", "D1"})));
  EXPECT_EQ(f.graph().check(), "");
  f.step(w);  // onto D1-B
  f.step(w);  // B
  f.step(w);  // onto A-B
  EXPECT_EQ(f.request(w), Verdict::OutOfOrder) << "A is u's first";
  f.step(u);  // onto D0-A
  f.step(u);  // A
  f.step(u);  // onto A-S: u's first visit of A is over
  EXPECT_EQ(f.request(w), Verdict::OutOfOrder) << "u's second visit of A comes before w's";
  f.step(u);  // S
  f.step(u);  // onto S-A
  f.step(u);  // A
  f.step(u);  // onto A-D0: gone from A
  EXPECT_EQ(f.request(w), Verdict::Granted);
}

TEST(PlanGraphTest, FollowersEnterAnArcOnceTheOneAheadHasEntered)
{
  // A triangle A-B-C driven one way round by two vehicles from docks off A.
  GraphBuilder b;
  b.node("A", 0, 0);
  b.node("B", 8, 0);
  b.node("C", 4, 6);
  b.node("D0", -3, 0, NodeKind::Dock);
  b.node("E0", 0, -3, NodeKind::Dock);
  b.arc("A", "B", 3);
  b.arc("B", "C", 3);
  b.arc("C", "A", 3);
  b.arc("D0", "A");
  b.arc("E0", "A");
  Fleet f(b);
  const VehicleIndex x = f.add("D0");
  const VehicleIndex y = f.add("E0");
  ASSERT_TRUE(f.commitByTime(x, f.route({"D0", "A", "B", "C", "A", "D0"}), 0.0));
  ASSERT_TRUE(f.commitByTime(y, f.route({"E0", "A", "B", "C", "A", "E0"}), 2.0));
  EXPECT_EQ(f.graph().check(), "");
  f.step(x);  // onto D0-A
  f.step(x);  // A
  f.step(y);  // onto E0-A
  EXPECT_EQ(f.request(y), Verdict::Occupied) << "x is in A";
  f.enter(x);  // onto A-B, its body still in A
  EXPECT_EQ(f.request(y), Verdict::Occupied);
  f.leave(x);
  f.step(y);  // A
  EXPECT_EQ(f.request(y), Verdict::Granted) << "x is on A-B, the same way: y follows";
  f.enter(y);
  EXPECT_EQ(f.state().arcQueue(f.state().currentStage(y).resource).size(), 2u);
}

TEST(PlanGraphTest, OncomingVisitsWaitUntilTheArcIsClear)
{
  Fleet f(corridor());
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  ASSERT_TRUE(f.commitLast(u, f.route({"D0", "A", "B", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(w, f.route({"D1", "B", "A", "B", "D1"})));
  EXPECT_EQ(f.graph().check(), "");
  f.step(u);  // onto D0-A
  f.step(u);  // A
  f.step(u);  // onto A-B
  f.step(w);  // onto D1-B
  EXPECT_EQ(f.request(w), Verdict::OutOfOrder) << "B is u's first";
  f.step(u);  // B
  EXPECT_EQ(f.request(w), Verdict::Occupied);
  f.step(u);  // back onto A-B
  EXPECT_EQ(f.request(w), Verdict::Granted) << "u has left B";
  f.step(w);  // B
  EXPECT_EQ(f.request(w), Verdict::Granted) << "u is on A-B on its way back to A, as w: w follows it";
}

TEST(PlanGraphTest, AHeadOnSwapInASingleLaneIsOrderedOneAfterTheOtherNeverCrosswise)
{
  Fleet f(corridor());
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  // u to D1's side and back, w to D0's side and back: placed by time, the second commit that would order the
  // corridor crosswise closes a cycle and goes behind everything instead.
  ASSERT_TRUE(f.commitByTime(u, f.route({"D0", "A", "B", "A", "D0"}), 0.0));
  ASSERT_TRUE(f.commitByTime(w, f.route({"D1", "B", "A", "B", "D1"}), 0.0));
  EXPECT_EQ(f.graph().check(), "");
  EXPECT_TRUE(f.graph().findCycle().empty());
}

TEST(PlanGraphTest, AJointReplansFailedCommitLeavesTheGraphAsItWas)
{
  Fleet f(corridor());
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  ASSERT_TRUE(f.commitByTime(u, f.route({"D0", "A", "B", "A", "D0"}), 0.0));
  // w's crosswise placement closes a cycle: without the fallback (a joint re-plan's commit) it fails, undone
  // without a copy of the graph...
  const std::vector<Stage> stages = f.route({"D1", "B", "A", "B", "D1"});
  std::vector<PlannedStage> planned;
  for (std::size_t i = 1; i < stages.size(); ++i)
    planned.push_back({stages[i], {1.0, 0.0}, static_cast<double>(i), false, kNoVisit});
  const PlanGraph before = f.graph();
  const PlanGraph::Prediction predicted = f.graph().predict(0.0);
  EXPECT_FALSE(f.graph().commit(w, planned, predicted, false));
  EXPECT_EQ(f.graph().key(), before.key());
  EXPECT_EQ(f.graph().chain(w), before.chain(w));
  // ... and exactly: what comes next gets the visit numbers it would have got.
  PlanGraph copy = before;
  ASSERT_TRUE(f.graph().commit(w, planned, predicted));
  ASSERT_TRUE(copy.commit(w, planned, predicted));
  EXPECT_EQ(f.graph().key(), copy.key());
  EXPECT_EQ(f.graph().chain(w), copy.chain(w));
  EXPECT_EQ(f.graph().check(), "");
}

TEST(PlanGraphTest, NothingMayBeOrderedAfterAParkedVehicle)
{
  GraphBuilder b = corridor();
  Fleet f(b);
  const VehicleIndex u = f.add("D0");
  f.add("D1");
  // A route through the other vehicle's parking would put a visit after its last one.
  EXPECT_FALSE(f.commitLast(u, f.route({"D0", "A", "B", "D1", "B", "A", "D0"})));
  f.state().replaceRoute(u, f.route({"D0"}));
  EXPECT_EQ(f.graph().check(), "");
}

TEST(PlanGraphTest, NothingOfARunningVehicleMayWaitForOneRetired)
{
  Fleet f(corridor());
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  // u drives to A and on into the arc A-B, then breaks down in transition; w had planned to pass through A after it.
  ASSERT_TRUE(f.commitLast(u, f.route({"D0", "A", "B", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(w, f.route({"D1", "B", "A", "B", "D1"})));
  f.step(u);
  f.step(u);
  f.enter(u);
  f.state().retire(u);
  f.graph().retire(u);
  EXPECT_TRUE(f.graph().retired(u));
  // w's visits of the arc and of A wait behind u's for ever: the check says so, whichever visit it names.
  EXPECT_NE(f.graph().check(), "");
  // Re-planned to stay home, nothing waits: the graph is sound again, and w is free.
  f.graph().dropPlanned(w);
  f.state().replaceRoute(w, f.route({"D1"}));
  EXPECT_EQ(f.graph().check(), "");
  EXPECT_EQ(f.graph().orderCheck(u), Verdict::RouteDone);
  // A new route for w that goes through what u covers is refused; one that stops short of it is taken.
  EXPECT_FALSE(f.commitLast(w, f.route({"D1", "B", "A", "B", "D1"})));
  f.state().replaceRoute(w, f.route({"D1"}));
  EXPECT_TRUE(f.commitLast(w, f.route({"D1", "B", "D1"})));
  f.step(w);
  f.step(w);
  EXPECT_EQ(f.graph().check(), "");
}

TEST(PlanGraphTest, PredictionsAddDwellAndWaitForTheVisitBefore)
{
  GraphBuilder b = corridor();
  b.node("S", 6, 3, NodeKind::Loading);
  b.arc("A", "S");
  Fleet f(b);
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  const std::vector<Stage> ru = f.route({"D0", "A", "S", "A", "D0"});
  std::vector<PlannedStage> pu;
  for (std::size_t i = 1; i < ru.size(); ++i)
    pu.push_back({ru[i], {10.0, 1.0}, 10.0 * static_cast<double>(i), false, kNoVisit});
  f.state().replaceRoute(u, ru);
  ASSERT_TRUE(f.graph().commit(u, pu, f.graph().predict(0.0)));
  const std::vector<Stage> rw = f.route({"D1", "B", "A", "S", "A", "B", "D1"});
  std::vector<PlannedStage> pw;
  for (std::size_t i = 1; i < rw.size(); ++i)
    pw.push_back({rw[i], {2.0, 1.0}, 200.0 + static_cast<double>(i), false, kNoVisit});
  f.state().replaceRoute(w, rw);
  ASSERT_TRUE(f.graph().commit(w, pw, f.graph().predict(0.0)));
  const PlanGraph::Prediction p = f.graph().predict(0.0);
  ASSERT_TRUE(p.acyclic);
  // u: dock left at 0 (dwell 0 at the start), then 10 s per stage.
  const std::vector<VisitId>& chain = f.graph().chain(u);
  EXPECT_DOUBLE_EQ(p.enter[chain[1]], 0.0);
  EXPECT_DOUBLE_EQ(p.enter[chain[2]], 10.0);
  // w reaches S only after u's visit there has left: u leaves S when it enters S-A (at 30) plus its clear (1 s).
  VisitId w_at_s = kNoVisit;
  for (VisitId x : f.graph().chain(w))
    if (f.graph().stageOf(x).resource == f.resourceOf("S"))
      w_at_s = x;
  ASSERT_NE(w_at_s, kNoVisit);
  // w is ordered behind both of u's visits of A; u leaves A the second time at 60 + 1.
  EXPECT_GE(p.enter[w_at_s], 61.0);
}

TEST(PlanGraphTest, AVehicleThatIsThereGoesAheadOfALateOneWhenNoCycleFollows)
{
  GraphBuilder b = corridor();
  b.node("S", 6, 3, NodeKind::Loading);
  b.arc("A", "S");
  b.node("E1", 9, -3, NodeKind::Dock);
  b.arc("E1", "B");
  Fleet f(b);
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  const VehicleIndex x = f.add("E1");
  ASSERT_TRUE(f.commitLast(u, f.route({"D0", "A", "S", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(w, f.route({"D1", "B", "D1"})));
  ASSERT_TRUE(f.commitLast(x, f.route({"E1", "B", "E1"})));
  // x is ordered behind w on B, but w has not even left its dock's arc... w's next visit is its arc, not B:
  f.step(x);  // E1-B
  EXPECT_EQ(f.request(x), Verdict::OutOfOrder);
  EXPECT_TRUE(f.graph().promote(x));
  EXPECT_EQ(f.request(x), Verdict::Granted);
  EXPECT_EQ(f.graph().check(), "");
  (void)u;
}

TEST(PlanGraphTest, VisitsWaitingForAVehicleToLeaveAreKnown)
{
  GraphBuilder b = corridor();
  b.node("S", 6, 3, NodeKind::Loading);
  b.arc("A", "S");
  Fleet f(b);
  const VehicleIndex u = f.add("D0");
  const VehicleIndex w = f.add("D1");
  ASSERT_TRUE(f.commitLast(u, f.route({"D0", "A", "S", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(w, f.route({"D1", "B", "A", "S", "A", "B", "D1"})));
  for (int k = 0; k < 4; ++k)
    f.step(u);  // u at S
  const std::vector<char> waiting = f.graph().waitingFor(u);
  // w's visit to S waits for u to leave S; w's visits before it (while it has not reached S) exit only after.
  bool w_s = false;
  for (VisitId x : f.graph().chain(w))
    if (f.graph().stageOf(x).resource == f.resourceOf("S"))
      w_s = waiting[x] != 0;
  EXPECT_TRUE(w_s);
  EXPECT_FALSE(waiting[f.graph().chain(w).front()]) << "w's dock is left before it reaches S";
}

TEST(PlanGraphTest, KeysTellOrdersApart)
{
  GraphBuilder b = corridor();
  b.node("S", 6, 3, NodeKind::Loading);
  b.arc("A", "S");
  Fleet f(b), g(b);
  for (Fleet* x : {&f, &g})
  {
    x->add("D0");
    x->add("D1");
  }
  ASSERT_TRUE(f.commitLast(0, f.route({"D0", "A", "S", "A", "D0"})));
  ASSERT_TRUE(f.commitLast(1, f.route({"D1", "B", "A", "S", "A", "B", "D1"})));
  ASSERT_TRUE(g.commitLast(1, g.route({"D1", "B", "A", "S", "A", "B", "D1"})));
  ASSERT_TRUE(g.commitLast(0, g.route({"D0", "A", "S", "A", "D0"})));
  EXPECT_NE(f.graph().key(), g.graph().key());
}

/// x and w both pass B, w ordered first; both are on their way, w on an arc it needs dwell_w seconds to drive.
struct ComingTo
{
  explicit ComingTo(double dwell_w) : f(layout())
  {
    w = f.add("D1");
    x = f.add("E1");
    // w's visit of B is planned first (entry 20 against x's 40); x passes B in 2 s and clears it in 1.
    EXPECT_TRUE(f.commitTimed(w, f.route({"D1", "B", "D1"}), 0.0, {{dwell_w, 0.0}, {1.0, 1.0}}));
    EXPECT_TRUE(f.commitTimed(x, f.route({"E1", "B", "E1"}), 20.0, {{1.0, 0.0}, {2.0, 1.0}}));
    f.step(w);  // onto D1-B at 0: its next visit is B, so it is about to come
    f.step(x);  // onto E1-B
  }
  static GraphBuilder layout()
  {
    GraphBuilder b = corridor();
    b.node("E1", 9, -3, NodeKind::Dock);
    b.arc("E1", "B");
    return b;
  }
  Fleet f;
  VehicleIndex w = kNoVehicle, x = kNoVehicle;
};

TEST(PlanGraphTest, AVehicleThatIsThereGoesAheadOfOneThatCannotComeBeforeItHasPassed)
{
  ComingTo c(30.0);
  EXPECT_EQ(c.f.request(c.x), Verdict::OutOfOrder);
  // Without the time, w counts as about to come; at 1 s, w cannot ask for B before 30 s, and x is gone by 1 + 3.
  EXPECT_FALSE(c.f.graph().promote(c.x));
  EXPECT_TRUE(c.f.graph().promote(c.x, 1.0));
  EXPECT_EQ(c.f.request(c.x), Verdict::Granted);
  EXPECT_EQ(c.f.graph().check(), "");
  // w now comes after x at B, and gets it once x has left.
  c.f.step(c.x);
  EXPECT_NE(c.f.request(c.w), Verdict::Granted);
  c.f.step(c.x);
  EXPECT_EQ(c.f.request(c.w), Verdict::Granted);
}

TEST(PlanGraphTest, AVehicleWaitsForOneOrderedBeforeItThatWillAskBeforeItCouldHavePassed)
{
  // w asks for B at 3 s; x, entering at 1 s, would hold it until 4 s.
  ComingTo c(3.0);
  EXPECT_EQ(c.f.request(c.x), Verdict::OutOfOrder);
  EXPECT_FALSE(c.f.graph().promote(c.x, 1.0));
  // Once w is late (its dwell over and it has not asked), waiting for it is still the order: it is about to come.
  EXPECT_FALSE(c.f.graph().promote(c.x, 10.0));
  EXPECT_EQ(c.f.request(c.x), Verdict::OutOfOrder);
}

}  // namespace
}  // namespace task_scheduler
