// Exhaustive verification of the supervisor's rule (decideRequest) on small instances: every interleaving of the
// moves it allows (grants and advances, one vehicle at a time, arc queues included in the state) is explored by
// depth-first search. Every reachable state must keep the invariants, and from every reachable state the state
// where every route is done must be reachable (reverse reachability): no deadlock, and since every move makes
// progress the state graph is acyclic, so no livelock either. Without a safety test (grant whenever there is
// room) the same instances must have deadlocks, so the check can fail.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "task_scheduler/banker_safety.h"
#include "task_scheduler/fleet_state.h"
#include "task_scheduler/invariants.h"
#include "task_scheduler/lookahead_safety.h"
#include "task_scheduler/modified_banker_safety.h"
#include "task_scheduler/request_decision.h"
#include "task_scheduler/resource_model.h"
#include "test_graphs.h"
#include "verification_instances.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeId;
using map_processing::NodeKind;
using testing::corridor;
using testing::crossing;
using testing::deadEnd;
using testing::GraphBuilder;
using testing::Instance;
using testing::ring2;
using testing::ring3;
using testing::square;
using testing::tourOptions;

struct Exploration
{
  std::size_t states = 0;
  std::size_t transitions = 0;
  std::size_t cannot_finish = 0;  ///< states from which the all-done state is unreachable
  std::size_t dead_ends = 0;      ///< states without any move that are not all-done (deadlocks proper)
  bool all_done_reached = false;
  std::vector<std::string> violations;
};

/// Depth-first search of every state reachable under the rule of test (nullptr: room only).
Exploration explore(const ResourceModel& model, const std::vector<ResourceId>& parkings,
                    const std::vector<std::vector<Stage>>& routes, SafetyTest* test)
{
  FleetState initial(model);
  for (std::size_t v = 0; v < parkings.size(); ++v)
  {
    initial.addVehicle(parkings[v]);
    initial.replaceRoute(static_cast<VehicleIndex>(v), routes[v]);
  }
  const auto n = static_cast<VehicleIndex>(parkings.size());
  auto allDone = [n](const FleetState& s)
  {
    for (VehicleIndex v = 0; v < n; ++v)
      if (!s.done(v) || s.inTransition(v))
        return false;
    return true;
  };

  Exploration result;
  std::unordered_map<std::string, std::uint32_t> index;
  std::vector<std::vector<std::uint32_t>> successors;
  std::vector<char> done;
  auto intern = [&](const FleetState& s, bool& inserted)
  {
    const auto [it, fresh] = index.emplace(s.key(), static_cast<std::uint32_t>(successors.size()));
    inserted = fresh;
    if (fresh)
    {
      successors.emplace_back();
      done.push_back(allDone(s) ? 1 : 0);
      if (result.violations.empty())
        result.violations = invariantViolations(s);
    }
    return it->second;
  };

  struct Frame
  {
    FleetState state;
    VehicleIndex next;
    std::uint32_t id;
  };
  std::vector<Frame> stack;
  bool inserted = false;
  const std::uint32_t root = intern(initial, inserted);
  stack.push_back({initial, 0, root});
  while (!stack.empty())
  {
    if (stack.back().next == n)
    {
      stack.pop_back();
      continue;
    }
    const VehicleIndex v = stack.back().next++;
    const std::uint32_t from = stack.back().id;
    FleetState s = stack.back().state;
    if (s.inTransition(v))
      s.clearPrevious(v);
    else if (decideRequest(s, test, v) == Verdict::Granted)
      s.enterNext(v);
    else
      continue;
    const std::uint32_t to = intern(s, inserted);
    successors[from].push_back(to);
    ++result.transitions;
    if (inserted)
      stack.push_back({std::move(s), 0, to});
  }

  result.states = successors.size();
  std::vector<std::vector<std::uint32_t>> predecessors(result.states);
  for (std::uint32_t a = 0; a < result.states; ++a)
    for (std::uint32_t b : successors[a])
      predecessors[b].push_back(a);
  std::vector<char> reaches(result.states, 0);
  std::vector<std::uint32_t> work;
  for (std::uint32_t a = 0; a < result.states; ++a)
    if (done[a])
    {
      reaches[a] = 1;
      work.push_back(a);
      result.all_done_reached = true;
    }
  while (!work.empty())
  {
    const std::uint32_t b = work.back();
    work.pop_back();
    for (std::uint32_t a : predecessors[b])
      if (!reaches[a])
      {
        reaches[a] = 1;
        work.push_back(a);
      }
  }
  for (std::uint32_t a = 0; a < result.states; ++a)
  {
    result.cannot_finish += reaches[a] ? 0 : 1;
    result.dead_ends += (!done[a] && successors[a].empty()) ? 1 : 0;
  }
  return result;
}

struct Totals
{
  std::size_t route_sets = 0;
  std::size_t banker_states = 0;
  std::size_t modified_states = 0;
  std::size_t lookahead_states = 0;
  std::size_t unsupervised_states = 0;
  std::size_t unsupervised_cannot_finish = 0;
  std::size_t unsupervised_dead_ends = 0;
  std::size_t route_sets_deadlocking_unsupervised = 0;
  std::size_t route_sets_where_modified_explores_more = 0;
};

Totals verify(const Instance& instance)
{
  const testing::InstanceModel models = testing::modelOf(instance);
  const ResourceModel& model = models.model();
  const auto options = tourOptions(instance);
  std::size_t combinations = 1;
  for (const auto& o : options)
    combinations *= o.size();
  // Sample evenly (a stride coprime with the count is not needed: every sampled set is distinct).
  const std::size_t stride = std::max<std::size_t>(1, combinations / instance.max_route_sets);

  std::vector<ResourceId> parkings;
  for (const auto& d : instance.docks)
    parkings.push_back(model.nodeResource(instance.builder.id(d)));

  Totals totals;
  BankerSafety banker;
  ModifiedBankerSafety modified;
  LookaheadSafety lookahead;
  for (std::size_t c = 0; c < combinations; c += stride)
  {
    std::vector<std::vector<Stage>> routes;
    std::size_t rest = c;
    for (const auto& o : options)
    {
      routes.push_back(model.stages(o[rest % o.size()]).stages);
      rest /= o.size();
    }
    ++totals.route_sets;
    const std::string label = instance.name + " route set " + std::to_string(c);

    const Exploration b = explore(model, parkings, routes, &banker);
    const Exploration m = explore(model, parkings, routes, &modified);
    const Exploration l = explore(model, parkings, routes, &lookahead);
    const Exploration u = explore(model, parkings, routes, nullptr);
    for (const Exploration* e : {&b, &m, &l, &u})
      EXPECT_TRUE(e->violations.empty()) << label << ": " << e->violations.front();
    EXPECT_TRUE(b.all_done_reached) << label;
    EXPECT_EQ(b.cannot_finish, 0u) << label << " (banker)";
    EXPECT_EQ(b.dead_ends, 0u) << label << " (banker)";
    EXPECT_TRUE(m.all_done_reached) << label;
    EXPECT_EQ(m.cannot_finish, 0u) << label << " (modified_banker)";
    EXPECT_EQ(m.dead_ends, 0u) << label << " (modified_banker)";
    EXPECT_TRUE(l.all_done_reached) << label;
    EXPECT_EQ(l.cannot_finish, 0u) << label << " (lookahead)";
    EXPECT_EQ(l.dead_ends, 0u) << label << " (lookahead)";
    EXPECT_GE(l.states, m.states) << label;  // it grants whatever the modified test grants
    EXPECT_LE(l.states, u.states) << label;
    // The modified test grants whatever the Banker's grants, so it reaches at least the same states.
    EXPECT_GE(m.states, b.states) << label;
    // Supervision only removes moves.
    EXPECT_LE(m.states, u.states) << label;

    totals.banker_states += b.states;
    totals.modified_states += m.states;
    totals.lookahead_states += l.states;
    totals.unsupervised_states += u.states;
    totals.unsupervised_cannot_finish += u.cannot_finish;
    totals.unsupervised_dead_ends += u.dead_ends;
    totals.route_sets_deadlocking_unsupervised += u.dead_ends > 0 ? 1 : 0;
    totals.route_sets_where_modified_explores_more += m.states > b.states ? 1 : 0;
  }
  std::printf(
    "[exhaustive] instance=%s vehicles=%zu resources=%zu route_sets=%zu states_banker=%zu "
    "states_modified_banker=%zu states_lookahead=%zu states_unsupervised=%zu unsupervised_deadlock_states=%zu "
    "route_sets_deadlocking_unsupervised=%zu\n",
    instance.name.c_str(), instance.docks.size(), model.resources().size(), totals.route_sets, totals.banker_states,
    totals.modified_states, totals.lookahead_states, totals.unsupervised_states, totals.unsupervised_dead_ends,
    totals.route_sets_deadlocking_unsupervised);
  if (instance.deadlocks_without_supervisor)
  {
    EXPECT_GT(totals.route_sets_deadlocking_unsupervised, 0u)
      << instance.name << ": expected deadlocks without the supervisor";
  }
  return totals;
}

TEST(ExhaustiveVerificationTest, RowOfDocksOnShortSpurs)
{
  verify(testing::dockRow(2, 2.2));
  verify(testing::dockRow(3, 2.2));
  verify(testing::dockRow(3, 2.0));
}

TEST(ExhaustiveVerificationTest, SingleLaneCorridorWithDocksAtBothEnds)
{
  verify(corridor(2, 1));
  verify(corridor(3, 1));
  verify(corridor(4, 1));
}

TEST(ExhaustiveVerificationTest, WideCorridorQueuesAndDirections)
{
  verify(corridor(3, 2));
  verify(corridor(4, 3));
}

TEST(ExhaustiveVerificationTest, RingOfFourResourcesWithFourVehicles)
{
  verify(ring2());
}

TEST(ExhaustiveVerificationTest, TwoWayTriangle)
{
  verify(ring3());
}

TEST(ExhaustiveVerificationTest, DeadEndSpur)
{
  verify(deadEnd(2));
  verify(deadEnd(3));
}

TEST(ExhaustiveVerificationTest, CrossingCorridors)
{
  verify(crossing(2));
  verify(crossing(3));
  verify(crossing(4));
}

TEST(ExhaustiveVerificationTest, ModifiedBankerReachesMoreStatesThanBanker)
{
  const Totals totals = verify(square());
  EXPECT_GT(totals.route_sets_where_modified_explores_more, 0u);
  EXPECT_GT(totals.modified_states, totals.banker_states);
}

}  // namespace
}  // namespace task_scheduler
