// Exhaustive verification of the tpg rule on the small instances of the safety tests: every interleaving of
// every vehicle's moves (grants as the plan order and the room allow them, with a vehicle going ahead of a late
// one where that keeps the order acyclic; releases) and of plan commits (a vehicle at its dock commits its next
// tour, its visits placed at the ends of the queues or by planned time among the others' predictions; a vehicle
// on its way re-commits the rest of its route by time) is explored by depth-first search. Arbitrary delays are
// arbitrary interleavings. Every reachable state must keep the fleet's invariants and the plan graph's (acyclic,
// nothing after a parked vehicle), and from every reachable state the state where every tour is done must be
// reachable: no deadlock, and no cycle of states that cannot make progress.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "task_scheduler/fleet_state.h"
#include "task_scheduler/invariants.h"
#include "task_scheduler/plan_graph.h"
#include "task_scheduler/resource_model.h"
#include "verification_instances.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeId;
using testing::Instance;

struct Node
{
  FleetState fleet;
  PlanGraph graph;
  std::vector<std::uint8_t> tours;  ///< per vehicle, tours committed so far
};

struct Exploration
{
  std::size_t states = 0;
  std::size_t transitions = 0;
  std::size_t commits_by_time = 0;  ///< commits whose placement by time was kept (no fallback)
  std::size_t promotions = 0;
  std::size_t cannot_finish = 0;
  std::size_t resting = 0;  ///< states with a vehicle resting away from its dock
  std::string violation;
};

/// The tour's stages after the first (the dock), placed by planned entry times start + 1, start + 2, ...
std::vector<PlannedStage> byTime(const std::vector<Stage>& stages, double start)
{
  std::vector<PlannedStage> planned;
  for (std::size_t i = 1; i < stages.size(); ++i)
    planned.push_back({stages[i], {1.0, 0.5}, start + static_cast<double>(i), false, kNoVisit});
  return planned;
}

/// The successors of a state in which vehicle v is at the end of its route: its next tour committed (and, with
/// rests, a way home from where it rests).
using Commits = std::function<void(const Node& s, VehicleIndex v, const std::function<void(Node)>& emit)>;

/// Each vehicle's tours (dock to dock) committed in turn, at the ends of the queues or by planned time.
Commits fixedTours(const std::vector<std::vector<std::vector<Stage>>>& tours, Exploration& result)
{
  return [&tours, &result](const Node& s, VehicleIndex v, const std::function<void(Node)>& emit)
  {
    if (s.tours[v] >= tours[v].size())
      return;
    const std::vector<Stage>& route = tours[v][s.tours[v]];
    Node last = s;
    last.fleet.replaceRoute(v, route);
    ++last.tours[v];
    if (last.graph.commitLast(v, {route.begin() + 1, route.end()}))
      emit(std::move(last));
    Node timed = s;
    timed.fleet.replaceRoute(v, route);
    ++timed.tours[v];
    if (timed.graph.commit(v, byTime(route, static_cast<double>(v)), timed.graph.predict(0.0)))
    {
      result.commits_by_time += 1;
      emit(std::move(timed));
    }
  };
}

/// With order false, grants only need room (the plan order is ignored): the control that shows the check can fail.
/// tour_counts: per vehicle, the tours it drives; commits: how a vehicle at the end of its route goes on.
Exploration exploreWith(const ResourceModel& model, const std::vector<ResourceId>& parkings,
                        const std::vector<std::size_t>& tour_counts, const Commits& commits, Exploration& result,
                        bool order = true)
{
  Node initial{FleetState(model), PlanGraph(model, 0.5), {}};
  for (ResourceId parking : parkings)
  {
    initial.fleet.addVehicle(parking);
    initial.graph.addVehicle(parking, 0.0);
  }
  initial.tours.assign(parkings.size(), 0);
  const auto n = static_cast<VehicleIndex>(parkings.size());
  const auto allDone = [&](const Node& s)
  {
    for (VehicleIndex v = 0; v < n; ++v)
      if (!s.fleet.done(v) || s.fleet.inTransition(v) || s.tours[v] < tour_counts[v])
        return false;
    return true;
  };
  const auto keyOf = [](const Node& s)
  { return s.fleet.key() + s.graph.key() + std::string(s.tours.begin(), s.tours.end()); };

  std::unordered_map<std::string, std::uint32_t> index;
  std::vector<std::vector<std::uint32_t>> successors;
  std::vector<char> done;
  std::vector<Node> stack;
  std::vector<std::uint32_t> stack_id;
  const auto visit = [&](Node s, std::uint32_t from)
  {
    const auto [it, fresh] = index.emplace(keyOf(s), static_cast<std::uint32_t>(successors.size()));
    if (from != UINT32_MAX)
    {
      successors[from].push_back(it->second);
      ++result.transitions;
    }
    if (!fresh)
      return;
    successors.emplace_back();
    done.push_back(allDone(s) ? 1 : 0);
    for (VehicleIndex v = 0; v < n; ++v)
      if (s.fleet.parking(v) != s.fleet.home(v))
      {
        ++result.resting;
        break;
      }
    if (result.violation.empty())
    {
      const std::vector<std::string> broken = invariantViolations(s.fleet);
      if (!broken.empty())
        result.violation = broken.front();
      else if (order && !s.graph.check().empty())
        result.violation = s.graph.check();
    }
    stack_id.push_back(it->second);
    stack.push_back(std::move(s));
  };
  visit(initial, UINT32_MAX);
  while (!stack.empty())
  {
    const Node s = std::move(stack.back());
    const std::uint32_t id = stack_id.back();
    stack.pop_back();
    stack_id.pop_back();
    for (VehicleIndex v = 0; v < n; ++v)
    {
      if (s.fleet.inTransition(v))
      {
        Node t = s;
        t.fleet.clearPrevious(v);
        if (order)
          t.graph.left(v);
        visit(std::move(t), id);
        continue;
      }
      if (s.fleet.done(v))
      {
        commits(s, v, [&](Node t) { visit(std::move(t), id); });
        continue;
      }
      // On its way: the rest of the route re-committed by time, from a node stage.
      if (order && !model.isArc(s.fleet.currentStage(v).resource))
      {
        Node again = s;
        const std::vector<Stage> rest(s.fleet.route(v).begin() + static_cast<std::ptrdiff_t>(s.fleet.stageIndex(v)),
                                      s.fleet.route(v).end());
        again.fleet.replaceRoute(v, rest);
        if (again.graph.commit(v, byTime(rest, 0.0), again.graph.predict(0.0)))
          visit(std::move(again), id);
      }
      if (s.fleet.physicalCheck(v) != Verdict::Granted)
        continue;
      Node t = s;
      Verdict verdict = order ? t.graph.orderCheck(v) : Verdict::Granted;
      if (verdict == Verdict::OutOfOrder && t.graph.promote(v))
      {
        ++result.promotions;
        verdict = t.graph.orderCheck(v);
      }
      if (verdict != Verdict::Granted)
        continue;
      t.fleet.enterNext(v);
      if (order)
        t.graph.entered(v, 0.0);
      visit(std::move(t), id);
    }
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
    result.cannot_finish += reaches[a] ? 0 : 1;
  return result;
}

Exploration explore(const ResourceModel& model, const std::vector<ResourceId>& parkings,
                    const std::vector<std::vector<std::vector<Stage>>>& tours, bool order = true)
{
  Exploration result;
  std::vector<std::size_t> counts;
  for (const auto& t : tours)
    counts.push_back(t.size());
  return exploreWith(model, parkings, counts, fixedTours(tours, result), result, order);
}

/// Tours with rests (task scheduler, tpg_rest_at_work): each tour goes from wherever the vehicle is through its
/// stops and ends at the last, where the vehicle rests if that is free as the supervisor requires (no other
/// vehicle's parking on the way, the rest on nobody's way); a resting vehicle may be sent home at any moment (what
/// the scheduler does when another plan needs the place; send_home false: never). Commits at the ends of the queues
/// or by planned time.
Commits restingTours(const map_processing::LaneGraph& graph, const ResourceModel& model,
                     const std::vector<std::vector<std::vector<NodeId>>>& stops, Exploration& result,
                     bool send_home = true)
{
  return
    [&graph, &model, &stops, &result, send_home](const Node& s, VehicleIndex v, const std::function<void(Node)>& emit)
  {
    const NodeId here = model.resource(s.fleet.currentStage(v).resource).nodes.front();
    const auto commit = [&](const std::vector<NodeId>& to, bool tour)
    {
      std::vector<NodeId> route_stops{here};
      for (NodeId stop : to)
        if (stop != route_stops.back())
          route_stops.push_back(stop);
      if (route_stops.size() < 2)
        return;
      const std::vector<Stage> route = model.stages(testing::shortestTour(graph, route_stops)).stages;
      const ResourceId end = route.back().resource;
      for (const Stage& stage : route)
        if (s.fleet.parkingOwner(stage.resource) != kNoVehicle && s.fleet.parkingOwner(stage.resource) != v)
          return;
      if (end != s.fleet.parking(v) && !s.fleet.mayRestAt(v, end))
        return;
      for (const bool by_time : {false, true})
      {
        Node t = s;
        t.fleet.setRest(v, end);
        t.fleet.replaceRoute(v, route);
        t.tours[v] += tour ? 1 : 0;
        const bool ok = by_time ? t.graph.commit(v, byTime(route, static_cast<double>(v)), t.graph.predict(0.0))
                                : t.graph.commitLast(v, {route.begin() + 1, route.end()});
        if (ok)
        {
          result.commits_by_time += by_time ? 1 : 0;
          emit(std::move(t));
        }
      }
    };
    if (s.tours[v] < stops[v].size())
      commit(stops[v][s.tours[v]], true);
    if (send_home && s.fleet.parking(v) != s.fleet.home(v) && s.fleet.currentStage(v).resource == s.fleet.parking(v))
      commit({model.resource(s.fleet.home(v)).nodes.front()}, false);
  };
}

/// Explores sampled route sets of an instance, each vehicle driving `rounds` tours (the same one again).
void verify(const Instance& instance, std::size_t rounds, std::size_t max_route_sets)
{
  const testing::InstanceModel models = testing::modelOf(instance);
  const ResourceModel& model = models.model();
  const auto options = testing::tourOptions(instance);
  std::size_t combinations = 1;
  for (const auto& o : options)
    combinations *= o.size();
  const std::size_t stride = std::max<std::size_t>(1, combinations / max_route_sets);
  std::vector<ResourceId> parkings;
  for (const auto& d : instance.docks)
    parkings.push_back(model.nodeResource(instance.builder.id(d)));
  std::size_t sets = 0, states = 0, by_time = 0, promotions = 0;
  for (std::size_t c = 0; c < combinations; c += stride)
  {
    std::vector<std::vector<std::vector<Stage>>> tours;
    std::size_t rest = c;
    for (const auto& o : options)
    {
      tours.emplace_back(rounds, model.stages(o[rest % o.size()]).stages);
      rest /= o.size();
    }
    const Exploration e = explore(model, parkings, tours);
    const std::string label = instance.name + " route set " + std::to_string(c);
    EXPECT_TRUE(e.violation.empty()) << label << ": " << e.violation;
    EXPECT_EQ(e.cannot_finish, 0u) << label;
    ++sets;
    states += e.states;
    by_time += e.commits_by_time;
    promotions += e.promotions;
  }
  std::printf(
    "[tpg exhaustive] instance=%s vehicles=%zu rounds=%zu route_sets=%zu states=%zu commits_by_time=%zu "
    "promotions=%zu\n",
    instance.name.c_str(), instance.docks.size(), rounds, sets, states, by_time, promotions);
  EXPECT_GT(states, 0u);
}

// The full set takes minutes and gigabytes (ring2: 6 million states); make test runs the smaller part, make bench
// (tpg_verification) all of it.
#ifndef TPG_VERIFICATION_FULL
#define TPG_VERIFICATION_FULL 0
#endif

TEST(TpgVerificationTest, SingleLaneCorridor)
{
  verify(testing::corridor(2, 1), 2, 4);
  if (TPG_VERIFICATION_FULL)
    verify(testing::corridor(3, 1), 1, 2);
}

TEST(TpgVerificationTest, WideCorridorQueuesAndDirections)
{
  verify(testing::corridor(3, 2), 1, TPG_VERIFICATION_FULL ? 2 : 1);
}

TEST(TpgVerificationTest, RingOfFourResourcesWithFourVehicles)
{
  if (TPG_VERIFICATION_FULL)
    verify(testing::ring2(), 1, 2);
}

TEST(TpgVerificationTest, TwoWayTriangle)
{
  verify(testing::ring3(), 1, TPG_VERIFICATION_FULL ? 3 : 1);
}

TEST(TpgVerificationTest, DeadEndSpur)
{
  verify(testing::deadEnd(2), 2, 4);
  verify(testing::deadEnd(3), 1, 2);
}

TEST(TpgVerificationTest, CrossingCorridors)
{
  verify(testing::crossing(2), 2, 4);
  verify(testing::crossing(3), 1, 2);
}

TEST(TpgVerificationTest, Square)
{
  verify(testing::square(), 2, 4);
}

TEST(TpgVerificationTest, RowOfDocksOnShortSpurs)
{
  verify(testing::dockRow(3, 2.2), 1, 4);
  verify(testing::dockRow(3, 2.0), 1, 4);
}

TEST(TpgVerificationTest, VehiclesRestWhereTheirWorkEndsAndAreSentHomeWhenNeeded)
{
  // The single-lane corridor with its stations S0 and S1 at dead ends: every vehicle works at one and rests at the
  // other, where the next vehicle has to work; two tours each (three vehicles: one).
  for (const std::size_t vehicles : {2u, 3u})
  {
    const Instance instance = testing::corridor(vehicles, 1);
    const ResourceModel model(instance.builder.graph(), testing::kVehicleLength, testing::kVehicleGap);
    const testing::GraphBuilder& b = instance.builder;
    const NodeId s0 = b.id("S0"), s1 = b.id("S1");
    std::vector<ResourceId> parkings;
    std::vector<std::vector<std::vector<NodeId>>> stops;
    for (std::size_t v = 0; v < vehicles; ++v)
    {
      parkings.push_back(model.nodeResource(b.id(instance.docks[v])));
      const std::vector<NodeId> tour = v % 2 == 0 ? std::vector<NodeId>{s0, s1} : std::vector<NodeId>{s1, s0};
      stops.emplace_back(vehicles == 2 ? 2 : 1, tour);
    }
    std::vector<std::size_t> counts;
    for (const auto& tours : stops)
      counts.push_back(tours.size());
    Exploration result;
    const Exploration e = exploreWith(model, parkings, counts, restingTours(b.graph(), model, stops, result), result);
    EXPECT_TRUE(e.violation.empty()) << instance.name << ": " << e.violation;
    EXPECT_EQ(e.cannot_finish, 0u) << instance.name;
    EXPECT_GT(e.resting, 0u);
    std::printf(
      "[tpg exhaustive] instance=%s_rests vehicles=%zu states=%zu resting=%zu commits_by_time=%zu promotions=%zu\n",
      instance.name.c_str(), vehicles, e.states, e.resting, e.commits_by_time, e.promotions);
    // The control: a vehicle that never leaves its rest keeps the other from its work.
    Exploration stuck;
    EXPECT_GT(
      exploreWith(model, parkings, counts, restingTours(b.graph(), model, stops, stuck, false), stuck).cannot_finish,
      0u);
  }
}

TEST(TpgVerificationTest, WithoutThePlanOrderTheSameInstancesDeadlock)
{
  // Grants on room alone: the single-lane corridor and the dead end have states from which nobody can finish.
  for (const Instance& instance : {testing::corridor(2, 1), testing::deadEnd(2)})
  {
    const ResourceModel model(instance.builder.graph(), testing::kVehicleLength, testing::kVehicleGap);
    const auto options = testing::tourOptions(instance);
    std::vector<ResourceId> parkings;
    std::vector<std::vector<std::vector<Stage>>> tours;
    for (std::size_t v = 0; v < instance.docks.size(); ++v)
    {
      parkings.push_back(model.nodeResource(instance.builder.id(instance.docks[v])));
      tours.push_back({model.stages(options[v].back()).stages});
    }
    EXPECT_GT(explore(model, parkings, tours, false).cannot_finish, 0u) << instance.name;
    EXPECT_EQ(explore(model, parkings, tours, true).cannot_finish, 0u) << instance.name;
  }
}

}  // namespace
}  // namespace task_scheduler
