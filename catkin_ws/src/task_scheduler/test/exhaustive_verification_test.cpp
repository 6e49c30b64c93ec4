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
#include "task_scheduler/route_geometry.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeId;
using map_processing::NodeKind;
using testing::GraphBuilder;

using NamePath = std::vector<std::string>;

struct Instance
{
  std::string name;
  GraphBuilder builder;
  std::vector<std::string> docks;     ///< one vehicle per dock
  std::vector<std::string> stations;  ///< tours visit one station (or two, if two_station_tours)
  bool two_station_tours = false;
  std::vector<std::vector<NamePath>> fixed_tours;  ///< per vehicle, instead of generated tours
  std::size_t max_route_sets = 64;
  bool deadlocks_without_supervisor = true;
  /// Resources from the footprints (buildPhysicalModel) instead of merging by distance: endpoints' spurs, and
  /// stages from a junction straight into an endpoint.
  bool physical = false;
};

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

std::vector<NodeId> shortestTour(const map_processing::LaneGraph& graph, const std::vector<NodeId>& stops)
{
  std::vector<NodeId> nodes{stops.front()};
  for (std::size_t i = 0; i + 1 < stops.size(); ++i)
  {
    const map_processing::GraphPath leg = graph.shortestPath(stops[i], stops[i + 1]);
    EXPECT_FALSE(leg.empty());
    nodes.insert(nodes.end(), leg.nodes.begin() + 1, leg.nodes.end());
  }
  return nodes;
}

/// Every vehicle's tours: dock -> station -> dock for every station, and dock -> s -> t -> dock if asked.
std::vector<std::vector<std::vector<NodeId>>> tourOptions(const Instance& instance)
{
  const auto& b = instance.builder;
  std::vector<std::vector<std::vector<NodeId>>> options(instance.docks.size());
  for (std::size_t v = 0; v < instance.docks.size(); ++v)
  {
    if (!instance.fixed_tours.empty())
    {
      for (const NamePath& tour : instance.fixed_tours[v])
      {
        std::vector<NodeId> nodes;
        for (const auto& name : tour)
          nodes.push_back(b.id(name));
        options[v].push_back(nodes);
      }
      continue;
    }
    const NodeId dock = b.id(instance.docks[v]);
    for (const auto& s : instance.stations)
      options[v].push_back(shortestTour(b.graph(), {dock, b.id(s), dock}));
    if (instance.two_station_tours)
      for (const auto& s : instance.stations)
        for (const auto& t : instance.stations)
          if (s != t)
            options[v].push_back(shortestTour(b.graph(), {dock, b.id(s), b.id(t), dock}));
  }
  return options;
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
  PhysicalModel physical;
  std::unique_ptr<ResourceModel> by_distance;
  if (instance.physical)
    physical = buildPhysicalModel(instance.builder.graph(), ArcSpacing());
  else
    by_distance =
      std::make_unique<ResourceModel>(instance.builder.graph(), testing::kVehicleLength, testing::kVehicleGap);
  const ResourceModel& model = instance.physical ? *physical.model : *by_distance;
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

/// D0 - J0 - C - J1 - D1 single-lane corridor, stations S0 off J0 and S1 off J1; extra docks D2 (off J0) and D3
/// (off J1) for more vehicles.
Instance corridor(std::size_t vehicles, std::uint32_t corridor_capacity)
{
  Instance in;
  in.name = "corridor" + std::to_string(vehicles) + (corridor_capacity > 1 ? "_wide" : "");
  auto& b = in.builder;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("J0", 2, 0);
  b.node("J1", 6, 0);
  b.node("D1", 8, 0, NodeKind::Dock);
  b.node("S0", 2, 2, NodeKind::Loading);
  b.node("S1", 6, 2, NodeKind::Loading);
  b.node("D2", 2, -2, NodeKind::Dock);
  b.node("D3", 6, -2, NodeKind::Dock);
  b.arc("D0", "J0");
  if (corridor_capacity > 1)
  {
    b.arc("J0", "J1", corridor_capacity);
  }
  else
  {
    b.node("C", 4, 0);
    b.arc("J0", "C");
    b.arc("C", "J1");
  }
  b.arc("J1", "D1");
  b.arc("J0", "S0");
  b.arc("J1", "S1");
  b.arc("J0", "D2");
  b.arc("J1", "D3");
  in.docks = {"D0", "D1", "D2", "D3"};
  in.docks.resize(vehicles);
  in.stations = {"S0", "S1"};
  in.two_station_tours = vehicles <= 3;
  in.max_route_sets = vehicles >= 4 ? 4 : vehicles == 3 ? 12 : 16;
  return in;
}

/// Two nodes joined by two one-way arcs, a ring of four capacity-1 resources, with two docks at each node:
/// four vehicles looping once or twice can fill it.
Instance ring2()
{
  Instance in;
  in.name = "ring2";
  auto& b = in.builder;
  b.node("n0", 0, 0);
  b.node("n1", 4, 0);
  b.curvedArc("n0", "n1", {2, 1.5}, 1, true);
  b.curvedArc("n1", "n0", {2, -1.5}, 1, true);
  b.node("A0", -1.5, 0.8, NodeKind::Dock);
  b.node("B0", -1.5, -0.8, NodeKind::Dock);
  b.node("A1", 5.5, 0.8, NodeKind::Dock);
  b.node("B1", 5.5, -0.8, NodeKind::Dock);
  for (const char* d : {"A0", "B0"})
    b.arc("n0", d);
  for (const char* d : {"A1", "B1"})
    b.arc("n1", d);
  in.docks = {"A0", "A1", "B0", "B1"};
  in.fixed_tours = {
    {{"A0", "n0", "n1", "n0", "A0"}, {"A0", "n0", "n1", "n0", "n1", "n0", "A0"}},
    {{"A1", "n1", "n0", "n1", "A1"}, {"A1", "n1", "n0", "n1", "n0", "n1", "A1"}},
    {{"B0", "n0", "n1", "n0", "B0"}, {"B0", "n0", "n1", "n0", "n1", "n0", "B0"}},
    {{"B1", "n1", "n0", "n1", "B1"}, {"B1", "n1", "n0", "n1", "n0", "n1", "B1"}},
  };
  in.max_route_sets = 8;
  return in;
}

/// A two-way triangle r0 r1 r2 with a dock outside and a station inside each corner.
Instance ring3()
{
  Instance in;
  in.name = "ring3";
  auto& b = in.builder;
  b.node("r0", 0, 0);
  b.node("r1", 4, 0);
  b.node("r2", 2, 3.46);
  b.arc("r0", "r1");
  b.arc("r1", "r2");
  b.arc("r2", "r0");
  b.node("D0", -1.3, -0.75, NodeKind::Dock);
  b.node("D1", 5.3, -0.75, NodeKind::Dock);
  b.node("D2", 2, 4.96, NodeKind::Dock);
  b.node("S0", 1.3, 0.75, NodeKind::Loading);
  b.node("S1", 2.7, 0.75, NodeKind::Loading);
  b.node("S2", 2, 1.96, NodeKind::Loading);
  b.arc("r0", "D0");
  b.arc("r1", "D1");
  b.arc("r2", "D2");
  b.arc("r0", "S0");
  b.arc("r1", "S1");
  b.arc("r2", "S2");
  in.docks = {"D0", "D1", "D2"};
  in.stations = {"S0", "S1", "S2"};
  return in;
}

/// A dead-end spur J - S (room for two) between docks: whoever is at S must leave through the spur.
Instance deadEnd(std::size_t vehicles)
{
  Instance in;
  in.name = "dead_end" + std::to_string(vehicles);
  auto& b = in.builder;
  b.node("J", 0, 0);
  b.node("S", 0, 3, NodeKind::Loading);
  b.node("D0", -3, 0, NodeKind::Dock);
  b.node("D1", 3, 0, NodeKind::Dock);
  b.node("D2", 0, -3, NodeKind::Dock);
  b.arc("J", "S", 2);
  b.arc("J", "D0");
  b.arc("J", "D1");
  b.arc("J", "D2");
  in.docks = {"D0", "D1", "D2"};
  in.docks.resize(vehicles);
  in.stations = {"S"};
  return in;
}

/// Two single-lane corridors N-S and E-W crossing at X; a dock beyond each arm end; tours go to another arm end.
Instance crossing(std::size_t vehicles)
{
  Instance in;
  in.name = "crossing" + std::to_string(vehicles);
  in.builder = testing::crossingLayout();
  const std::vector<std::string> docks = {"DN", "DE", "DS", "DW"};
  in.docks.assign(docks.begin(), docks.begin() + static_cast<std::ptrdiff_t>(vehicles));
  in.stations = {"N", "E", "S", "W"};
  in.max_route_sets = vehicles >= 4 ? 4 : vehicles == 3 ? 12 : 16;
  return in;
}

/// The layout where the modified test grants what the Banker's denies (see SafetyTestTest): v loops
/// U X Z Y U from its dock, w goes from its dock at X to a station S off Y and back along the diagonal Y-X.
Instance square()
{
  Instance in;
  in.name = "square";
  in.builder = testing::squareLayout();
  in.docks = {"DV", "DW"};
  in.fixed_tours = {
    {{"DV", "U", "X", "Z", "Y", "U", "DV"}, {"DV", "U", "Y", "Z", "X", "U", "DV"}},
    {{"DW", "X", "Y", "S", "Y", "X", "DW"}, {"DW", "X", "Z", "Y", "S", "Y", "X", "DW"}},
  };
  return in;
}

/// A row of docks on 0.8 m spurs (each dock with its spur one resource, entered straight from its junction), a
/// station and a truck at the lane's two ends; junctions pitch apart (2 m: one resource, 2.2 m: each its own).
Instance dockRow(std::size_t vehicles, double pitch)
{
  Instance in;
  in.name = "dock_row" + std::to_string(vehicles) + (pitch < 2.1 ? "_tight" : "");
  in.builder = testing::dockRowLayout(static_cast<int>(vehicles), pitch, 0.8);
  in.physical = true;
  for (std::size_t k = 1; k <= vehicles; ++k)
    in.docks.push_back("D" + std::to_string(k));
  in.stations = {"S", "T"};
  in.two_station_tours = vehicles <= 2;
  in.max_route_sets = vehicles >= 3 ? 8 : 16;
  return in;
}

TEST(ExhaustiveVerificationTest, RowOfDocksOnShortSpurs)
{
  verify(dockRow(2, 2.2));
  verify(dockRow(3, 2.2));
  verify(dockRow(3, 2.0));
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
