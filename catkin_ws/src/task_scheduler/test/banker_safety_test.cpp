// The two safety tests on hand-placed states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>

#include "task_scheduler/banker_safety.h"
#include "task_scheduler/fleet_state.h"
#include "task_scheduler/lookahead_safety.h"
#include "task_scheduler/modified_banker_safety.h"
#include "task_scheduler/request_decision.h"
#include "task_scheduler/safety_test.h"
#include "task_scheduler/sequential_completion.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::GraphBuilder;

/// A fleet on a hand-made layout, moved by hand (unchecked).
struct Scene
{
  explicit Scene(const GraphBuilder& builder)
    : b(builder), model(b.graph(), testing::kVehicleLength, testing::kVehicleGap), state(model)
  {
  }

  VehicleIndex vehicle(std::initializer_list<const char*> route)
  {
    const auto nodes = b.path(route);
    const VehicleIndex v = state.addVehicle(model.nodeResource(nodes.front()));
    state.replaceRoute(v, model.stages(nodes).stages);
    return v;
  }

  /// Moves v until its current stage is the k-th visit of the named node (k = 1: first).
  void moveToNode(VehicleIndex v, const char* name, int k = 1)
  {
    const ResourceId r = model.nodeResource(b.id(name));
    int seen = 0;
    while (true)
    {
      if (state.currentStage(v).resource == r && ++seen == k)
        return;
      ASSERT_FALSE(state.done(v)) << "route never reaches " << name;
      state.enterNext(v);
      state.clearPrevious(v);
    }
  }

  /// Moves v one stage on (onto the arc after the node it is at).
  void moveOn(VehicleIndex v)
  {
    state.enterNext(v);
    state.clearPrevious(v);
  }

  GraphBuilder b;
  ResourceModel model;
  FleetState state;
};

/// D0 - J0 - C - J1 - D1 with stations S0 off J0 and S1 off J1.
GraphBuilder corridor()
{
  GraphBuilder b;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("J0", 2, 0);
  b.node("C", 4, 0);
  b.node("J1", 6, 0);
  b.node("D1", 8, 0, NodeKind::Dock);
  b.node("S0", 2, 2, NodeKind::Loading);
  b.node("S1", 6, 2, NodeKind::Loading);
  b.arc("D0", "J0");
  b.arc("J0", "C");
  b.arc("C", "J1");
  b.arc("J1", "D1");
  b.arc("J0", "S0");
  b.arc("J1", "S1");
  return b;
}

TEST(SafetyTestFactoryTest, MakesTestsByName)
{
  EXPECT_EQ(makeSafetyTest("banker")->name(), "banker");
  EXPECT_EQ(makeSafetyTest("modified_banker")->name(), "modified_banker");
  try
  {
    makeSafetyTest("optimistic");
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("optimistic"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("modified_banker"), std::string::npos);
  }
}

TEST(BankerSafetyTest, IdleFleetIsSafe)
{
  Scene s(corridor());
  s.vehicle({"D0"});
  s.vehicle({"D1", "J1", "S1", "J1", "D1"});
  BankerSafety banker;
  EXPECT_TRUE(banker.isSafe(s.state, 1));
}

TEST(BankerSafetyTest, HeadOnInTheCorridorIsUnsafe)
{
  Scene s(corridor());
  const VehicleIndex east = s.vehicle({"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"});
  const VehicleIndex west = s.vehicle({"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"});
  s.moveToNode(east, "C");
  s.moveOn(west);  // on the dock arc: east can still finish first
  BankerSafety banker;
  ModifiedBankerSafety modified;
  EXPECT_TRUE(banker.isSafe(s.state, west));
  s.moveOn(west);  // at J1, facing east's vehicle in the corridor
  EXPECT_FALSE(banker.isSafe(s.state, west));
  EXPECT_FALSE(modified.isSafe(s.state, west));
  EXPECT_FALSE(modified.isSafe(s.state, east));
  std::vector<char> finishable;
  banker.findFinishable(s.state, finishable);
  EXPECT_EQ(finishable, (std::vector<char>{0, 0}));
}

TEST(BankerSafetyTest, VehiclesQueuedOnOneArcFinishInTheirOrder)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 8, 0);
  b.node("c", 4, 4);
  b.node("P0", -2, 1, NodeKind::Dock);
  b.node("P1", -2, -1, NodeKind::Dock);
  b.arc("a", "b", 4, true);
  b.arc("b", "c", 1, true);
  b.arc("c", "a", 1, true);
  b.arc("a", "P0");
  b.arc("a", "P1");
  Scene s(b);
  const VehicleIndex first = s.vehicle({"P0", "a", "b", "c", "a", "P0"});
  const VehicleIndex second = s.vehicle({"P1", "a", "b", "c", "a", "P1"});
  s.moveToNode(first, "a");
  s.moveOn(first);
  s.moveToNode(second, "a");
  s.moveOn(second);
  ASSERT_EQ(s.state.holderQueue(s.state.currentStage(first).resource), (std::vector<VehicleIndex>{first, second}));
  BankerSafety banker;
  std::vector<char> finishable;
  banker.findFinishable(s.state, finishable);
  EXPECT_EQ(finishable, (std::vector<char>{1, 1}));
}

TEST(BankerSafetyTest, OfflineVehiclesAreStaticObstacles)
{
  Scene s(corridor());
  const VehicleIndex broken = s.vehicle({"D0", "J0", "C", "J0", "D0"});
  const VehicleIndex through = s.vehicle({"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"});
  s.moveToNode(broken, "C");
  s.state.setOnline(broken, false);
  BankerSafety banker;
  EXPECT_FALSE(banker.isSafe(s.state, through));  // its route crosses C
  s.state.replaceRoute(through, s.model.stages(s.b.path({"D1", "J1", "S1", "J1", "D1"})).stages);
  EXPECT_TRUE(banker.isSafe(s.state, through));  // the broken vehicle need not finish
  std::vector<char> finishable;
  banker.findFinishable(s.state, finishable);
  EXPECT_EQ(finishable, (std::vector<char>{0, 1}));
}

TEST(ModifiedBankerSafetyTest, AcceptsWhatTheBankerRefusesWhenTheMoverCanClearTheWay)
{
  Scene s(testing::squareLayout());
  const VehicleIndex v = s.vehicle({"DV", "U", "X", "Z", "Y", "U", "DV"});
  const VehicleIndex w = s.vehicle({"DW", "X", "Y", "S", "Y", "X", "DW"});
  s.moveToNode(w, "Y", 2);  // back from the station, about to take the diagonal to X
  s.moveToNode(v, "U");
  s.moveOn(v);  // on U-X
  BankerSafety banker;
  ModifiedBankerSafety modified;
  ASSERT_TRUE(banker.isSafe(s.state, v));
  s.moveOn(v);  // at X: on w's way, and w at Y is on v's
  const std::string before = s.state.key();
  EXPECT_FALSE(banker.isSafe(s.state, v));
  EXPECT_TRUE(modified.isSafe(s.state, v));  // v goes on to X-Z, then w finishes, then v
  EXPECT_EQ(s.state.key(), before);
  std::vector<char> finishable;
  banker.findFinishable(s.state, finishable);
  EXPECT_EQ(finishable, (std::vector<char>{0, 0}));
  modified.findFinishable(s.state, finishable);
  EXPECT_EQ(finishable, (std::vector<char>{1, 1}));
  EXPECT_EQ(s.state.key(), before);
}

TEST(ModifiedBankerSafetyTest, RefusesWhenTheMoverCannotGetOutOfTheWay)
{
  GraphBuilder b = testing::squareLayout();
  b.node("DZ", 6, 4, NodeKind::Dock);
  b.arc("Z", "DZ");
  Scene s(b);
  const VehicleIndex v = s.vehicle({"DV", "U", "X", "Z", "Y", "U", "DV"});
  const VehicleIndex w = s.vehicle({"DW", "X", "Y", "S", "Y", "X", "DW"});
  const VehicleIndex u = s.vehicle({"DZ", "Z", "X", "Z", "DZ"});
  s.moveToNode(w, "Y", 2);
  s.moveToNode(u, "Z");
  s.moveOn(u);  // on Z-X, coming toward X
  s.state.setOnline(u, false);
  s.moveToNode(v, "X");
  ModifiedBankerSafety modified;
  EXPECT_FALSE(modified.isSafe(s.state, v));  // v cannot move on to X-Z against u
  EXPECT_FALSE(modified.isSafe(s.state, w));
}

/// The modified Banker's test as the paper states it, without shortcuts.
bool referenceModifiedBanker(FleetState& s, VehicleIndex mover)
{
  SequentialCompletion completion;
  if (completion.run(s) == 0)
    return true;
  if (!s.candidate(mover))
    return false;
  std::size_t steps = 0;
  bool safe = false;
  while (!s.done(mover) && s.canStepAlone(mover))
  {
    s.step(mover);
    ++steps;
    if (completion.run(s) == 0)
    {
      safe = true;
      break;
    }
  }
  for (; steps > 0; --steps)
    s.unstep(mover);
  return safe;
}

/// A vehicle at each of the layout's docks, its route to a random station and back.
void addRoundTrips(const testing::Layout& layout, const ResourceModel& model, std::mt19937& rng, FleetState& state)
{
  std::uniform_int_distribution<std::size_t> station(0, layout.stations.size() - 1);
  for (std::size_t v = 0; v < layout.docks.size(); ++v)
  {
    const VehicleIndex i = state.addVehicle(model.nodeResource(layout.docks[v]));
    const auto s = layout.stations[station(rng)];
    auto there = layout.graph.shortestPath(layout.docks[v], s);
    const auto back = layout.graph.shortestPath(s, layout.docks[v]);
    there.nodes.insert(there.nodes.end(), back.nodes.begin() + 1, back.nodes.end());
    there.arcs.insert(there.arcs.end(), back.arcs.begin(), back.arcs.end());
    state.replaceRoute(i, model.stages(there).stages);
  }
}

TEST(ModifiedBankerSafetyTest, AgreesWithThePlainDefinitionOnRandomStates)
{
  // Random states, safe or not (moves are made with room checks only), on grids with clusters, some vehicles
  // offline: the shortcuts must never change an answer.
  std::mt19937 rng(2024);
  std::size_t compared = 0, accepted = 0, banker_refused = 0, only_modified = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const testing::Layout layout = testing::gridLayout(5, 5, 2.0, 8, 6, rng, trial % 2 == 0);
    const ResourceModel model(layout.graph, testing::kVehicleLength, testing::kVehicleGap);
    FleetState state(model);
    addRoundTrips(layout, model, rng, state);
    ModifiedBankerSafety modified;
    BankerSafety banker;
    std::uniform_int_distribution<VehicleIndex> pick(0, static_cast<VehicleIndex>(state.vehicleCount() - 1));
    for (int move = 0; move < 400; ++move)
    {
      const VehicleIndex v = pick(rng);
      if (rng() % 50 == 0)
        state.setOnline(v, !state.online(v));
      if (state.inTransition(v))
      {
        state.clearPrevious(v);
        continue;
      }
      if (decideRequest(state, nullptr, v) != Verdict::Granted)
        continue;
      state.step(v);
      const std::string before = state.key();
      const bool expected = referenceModifiedBanker(state, v);
      ASSERT_EQ(modified.isSafe(state, v), expected) << "trial " << trial << " move " << move;
      ASSERT_EQ(state.key(), before);
      const bool banker_safe = banker.isSafe(state, v);
      banker_refused += banker_safe ? 0 : 1;
      only_modified += expected && !banker_safe ? 1 : 0;
      state.unstep(v);
      ++compared;
      accepted += expected ? 1 : 0;
      state.enterNext(v);
    }
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_GT(accepted, 100u);
  EXPECT_GT(banker_refused, 100u);
  EXPECT_GT(only_modified, 10u) << "too few states where the modification matters";
  std::printf("[modified_banker] compared=%zu accepted=%zu banker_refused=%zu only_modified=%zu\n", compared, accepted,
              banker_refused, only_modified);
}

TEST(LookaheadSafetyTest, AfterItsGrantsEveryOnlineVehicleCountsAsFinishable)
{
  // The supervisor keeps vehicles the rule cannot show to finish blocked after a fault. Lookahead grants into
  // states only its search shows safe; judged by the Modified Banker's test alone, such states blocked vehicles
  // for good (S1 with a link cut). Random grids and routes, moves only where lookahead grants, vehicles going
  // offline and back: in every state reached, each candidate must count as finishable.
  std::mt19937 rng(77);
  std::size_t checked = 0, beyond_modified = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const testing::Layout layout = testing::gridLayout(5, 5, 2.0, 8, 6, rng, trial % 2 == 0);
    const ResourceModel model(layout.graph, testing::kVehicleLength, testing::kVehicleGap);
    FleetState state(model);
    addRoundTrips(layout, model, rng, state);
    LookaheadSafety lookahead;
    ModifiedBankerSafety modified;
    std::uniform_int_distribution<VehicleIndex> pick(0, static_cast<VehicleIndex>(state.vehicleCount() - 1));
    std::vector<char> finishable, by_modified;
    for (int move = 0; move < 300; ++move)
    {
      const VehicleIndex v = pick(rng);
      if (rng() % 40 == 0)
        state.setOnline(v, !state.online(v));
      if (state.inTransition(v))
      {
        state.clearPrevious(v);
        continue;
      }
      if (decideRequest(state, nullptr, v) != Verdict::Granted)
        continue;
      state.step(v);
      const bool safe = lookahead.isSafe(state, v);
      state.unstep(v);
      if (!safe)
        continue;
      state.enterNext(v);
      bool all_online = true;
      for (VehicleIndex u = 0; u < state.vehicleCount(); ++u)
        all_online = all_online && state.online(u);
      if (!all_online)
        continue;  // with a vehicle offline its search may fail: it cannot move the obstacle either
      const std::string before = state.key();
      lookahead.findFinishable(state, finishable);
      modified.findFinishable(state, by_modified);
      ASSERT_EQ(state.key(), before);
      for (VehicleIndex u = 0; u < state.vehicleCount(); ++u)
      {
        ASSERT_TRUE(!state.candidate(u) || finishable[u]) << "trial " << trial << " move " << move << " vehicle " << u;
        beyond_modified += state.candidate(u) && !by_modified[u] ? 1 : 0;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 500u);
  EXPECT_GT(beyond_modified, 0u) << "no state where the Modified Banker's test alone would have blocked a vehicle";
  std::printf("[lookahead] checked=%zu candidates_only_its_search_finishes=%zu\n", checked, beyond_modified);
}

}  // namespace
}  // namespace task_scheduler
