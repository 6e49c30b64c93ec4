// The supervisor on hand-made situations: a head-on single lane, a ring at capacity, a dead-end spur, crossing
// corridors, the case where the modified Banker's test grants what the Banker's denies, faults, fairness, metrics.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "fleet_driver.h"
#include "task_scheduler/request_decision.h"
#include "task_scheduler/supervisor.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeKind;
using testing::GraphBuilder;

const char* const kTests[] = {"banker", "modified_banker", "lookahead"};

/// A layout, its resources and a supervisor, with the time advancing by one second per event.
struct World
{
  World(const GraphBuilder& builder, const std::string& test)
    : b(builder), model(b.graph(), testing::kVehicleLength, testing::kVehicleGap), supervisor(model, params(test))
  {
  }

  static SchedulerParams params(const std::string& test)
  {
    SchedulerParams p;
    p.supervisor = test;
    return p;
  }

  void add(const std::string& id, const char* dock)
  {
    supervisor.addVehicle(id, b.id(dock), tick());
    ids.push_back(id);
  }
  bool route(const std::string& id, std::initializer_list<const char*> names)
  {
    return supervisor.setRoute(id, b.path(names), tick());
  }
  Verdict request(const std::string& id) { return supervisor.request(id, tick()); }
  void advance(const std::string& id) { supervisor.advance(id, tick()); }
  /// Requests and advances until the vehicle's current stage covers the k-th visit of the node on its route.
  void driveTo(const std::string& id, const char* name, int k = 1)
  {
    const ResourceId r = model.nodeResource(b.id(name));
    const VehicleIndex v = supervisor.index(id);
    int seen = 0;
    while (true)
    {
      if (supervisor.state().currentStage(v).resource == r && ++seen == k)
        return;
      ASSERT_EQ(request(id), Verdict::Granted) << id << " on its way to " << name;
      advance(id);
    }
  }
  bool at(const std::string& id, const char* name) const
  {
    return supervisor.state().currentStage(supervisor.index(id)).resource == model.nodeResource(b.id(name));
  }
  double tick() { return now += 1.0; }

  GraphBuilder b;
  ResourceModel model;
  Supervisor supervisor;
  std::vector<std::string> ids;
  double now = 0.0;
};

/// D0 - J0 - C - J1 - D1: a single two-way lane between J0 and J1; stations S0 off J0, S1 off J1; extra docks
/// D2 off J0, D3 off J1.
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
  b.node("D2", 2, -2, NodeKind::Dock);
  b.node("D3", 6, -2, NodeKind::Dock);
  b.arc("D0", "J0");
  b.arc("J0", "C");
  b.arc("C", "J1");
  b.arc("J1", "D1");
  b.arc("J0", "S0");
  b.arc("J1", "S1");
  b.arc("J0", "D2");
  b.arc("J1", "D3");
  return b;
}

/// +1 travelling east, -1 west, 0 elsewhere than the corridor J0-C-J1 (a vehicle on C heads the way it came).
int corridorHeading(const World& w, VehicleIndex v)
{
  const FleetState& s = w.supervisor.state();
  const ResourceId c = w.model.nodeResource(w.b.id("C"));
  auto arcHeading = [&](const Stage& stage)
  {
    if (!w.model.isArc(stage.resource))
      return 0;
    const auto& arc = w.model.graph().arc(w.model.resource(stage.resource).arc);
    const bool corridor_arc = arc.from == w.b.id("J0") || arc.from == w.b.id("C");
    if (!corridor_arc || (arc.to != w.b.id("C") && arc.to != w.b.id("J1")))
      return 0;
    return stage.direction == Direction::Forward ? 1 : -1;
  };
  const Stage& here = s.currentStage(v);
  if (here.resource == c)
    return arcHeading(s.route(v)[s.stageIndex(v) - 1]);
  if (const int h = arcHeading(here))
    return h;
  return s.inTransition(v) ? arcHeading(s.trailingStage(v)) : 0;
}

TEST(SupervisorTest, ParametersChooseTheSafetyTest)
{
  const ResourceModel model(corridor().graph(), testing::kVehicleLength, testing::kVehicleGap);
  for (const char* name : kTests)
    EXPECT_EQ(Supervisor(model, World::params(name)).safetyTestName(), name);
  EXPECT_THROW(Supervisor(model, World::params("optimistic")), std::invalid_argument);
  EXPECT_THROW(Supervisor(model, std::unique_ptr<SafetyTest>()), std::invalid_argument);
}

TEST(SupervisorTest, HeadOnInASingleLaneTheSecondWaitsUntilTheFirstHasCleared)
{
  for (const char* test : kTests)
  {
    World w(corridor(), test);
    w.add("east", "D0");
    w.add("west", "D1");
    ASSERT_TRUE(w.route("east", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
    ASSERT_TRUE(w.route("west", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
    w.driveTo("east", "C");
    ASSERT_EQ(w.request("west"), Verdict::Granted);  // onto its dock arc: east can still pass
    w.advance("west");
    EXPECT_EQ(w.request("west"), Verdict::Unsafe) << test;  // J1 would shut east in
    EXPECT_EQ(w.supervisor.waiting(), std::vector<std::string>{"west"});
    EXPECT_EQ(w.supervisor.waitReason("west"), Verdict::Unsafe);
    w.driveTo("east", "S1");
    // Once east was past J1, into the spur to S1, west was given J1 and the corridor: east waits at S1 until the
    // corridor is clear.
    EXPECT_EQ(w.supervisor.takeGrants(), std::vector<std::string>{"west"}) << test;
    EXPECT_TRUE(w.supervisor.waiting().empty());

    std::mt19937 rng(7);
    for (int run = 0; run < 200; ++run)
    {
      World r(corridor(), test);
      r.add("east", "D0");
      r.add("west", "D1");
      r.add("east2", "D2");
      r.add("west2", "D3");
      ASSERT_TRUE(r.route("east", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
      ASSERT_TRUE(r.route("west", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
      ASSERT_TRUE(r.route("east2", {"D2", "J0", "C", "J1", "S1", "J1", "C", "J0", "D2"}));
      ASSERT_TRUE(r.route("west2", {"D3", "J1", "C", "J0", "S0", "J0", "C", "J1", "D3"}));
      int opposite = 0;
      const auto result = testing::driveToCompletion(r.supervisor, r.ids, rng, r.now,
                                                     [&](const Supervisor& s)
                                                     {
                                                       bool e = false, wst = false;
                                                       for (VehicleIndex v = 0; v < s.state().vehicleCount(); ++v)
                                                       {
                                                         const int h = corridorHeading(r, v);
                                                         e = e || h > 0;
                                                         wst = wst || h < 0;
                                                       }
                                                       opposite += (e && wst) ? 1 : 0;
                                                     });
      ASSERT_TRUE(result.completed) << test << " run " << run;
      ASSERT_TRUE(result.violations.empty()) << result.violations.front();
      ASSERT_EQ(opposite, 0) << test << " run " << run << ": vehicles met head-on in the corridor";
    }
  }
}

/// A one-way ring R0 -> R1 -> R2 -> R0 of capacity-1 arcs: six resources. Two docks off each node.
GraphBuilder ring()
{
  GraphBuilder b;
  b.node("R0", 0, 0);
  b.node("R1", 4, 0);
  b.node("R2", 2, 3.46);
  b.arc("R0", "R1", 1, true);
  b.arc("R1", "R2", 1, true);
  b.arc("R2", "R0", 1, true);
  b.node("A0", -1.5, 0.3, NodeKind::Dock);
  b.node("B0", -0.3, -1.5, NodeKind::Dock);
  b.node("A1", 5.5, 0.3, NodeKind::Dock);
  b.node("B1", 4.3, -1.5, NodeKind::Dock);
  b.node("A2", 1.25, 4.9, NodeKind::Dock);
  b.node("B2", 2.75, 4.9, NodeKind::Dock);
  for (const char* d : {"A0", "B0"})
    b.arc("R0", d);
  for (const char* d : {"A1", "B1"})
    b.arc("R1", d);
  for (const char* d : {"A2", "B2"})
    b.arc("R2", d);
  return b;
}

const std::vector<std::vector<const char*>> kRingLoops = {
  {"A0", "R0", "R1", "R2", "R0", "A0"}, {"A1", "R1", "R2", "R0", "R1", "A1"}, {"A2", "R2", "R0", "R1", "R2", "A2"},
  {"B0", "R0", "R1", "R2", "R0", "B0"}, {"B1", "R1", "R2", "R0", "R1", "B1"}, {"B2", "R2", "R0", "R1", "R2", "B2"},
};

/// Runs k ring loops with room checks only (no safety test); returns whether every route finished.
bool unsupervisedRing(std::size_t k, std::mt19937* rng, const std::vector<std::size_t>& script = {})
{
  const GraphBuilder b = ring();
  const ResourceModel model(b.graph(), testing::kVehicleLength, testing::kVehicleGap);
  FleetState s(model);
  for (std::size_t v = 0; v < k; ++v)
  {
    std::vector<map_processing::NodeId> nodes;
    for (const char* n : kRingLoops[v])
      nodes.push_back(b.id(n));
    s.addVehicle(model.nodeResource(nodes.front()));
    s.replaceRoute(static_cast<VehicleIndex>(v), model.stages(nodes).stages);
  }
  auto act = [&s](VehicleIndex v)
  {
    if (s.inTransition(v))
    {
      s.clearPrevious(v);
      return true;
    }
    if (decideRequest(s, nullptr, v) != Verdict::Granted)
      return false;
    s.enterNext(v);
    return true;
  };
  for (std::size_t v : script)
  {
    EXPECT_TRUE(act(static_cast<VehicleIndex>(v)));
    EXPECT_TRUE(act(static_cast<VehicleIndex>(v)));
  }
  while (true)
  {
    std::vector<VehicleIndex> order(k);
    for (std::size_t v = 0; v < k; ++v)
      order[v] = static_cast<VehicleIndex>(v);
    if (rng)
      std::shuffle(order.begin(), order.end(), *rng);
    bool acted = false;
    for (VehicleIndex v : order)
      if (act(v))
      {
        acted = true;
        break;
      }
    if (!acted)
    {
      for (VehicleIndex v = 0; v < k; ++v)
        if (!s.done(v))
          return false;
      return true;
    }
  }
}

TEST(SupervisorTest, RingAtCapacity)
{
  // Without supervision: with one vehicle fewer than the ring has places, the ring can never fill, so every
  // order finishes; with as many vehicles as places, filling it deadlocks.
  std::mt19937 rng(11);
  for (int run = 0; run < 200; ++run)
    ASSERT_TRUE(unsupervisedRing(5, &rng)) << "run " << run;
  // A0, A1, A2 onto their node and the arc after it; B0, B1, B2 onto the nodes behind them.
  const std::vector<std::size_t> fill = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 4, 4, 5, 5};
  EXPECT_FALSE(unsupervisedRing(6, nullptr, fill));

  for (const char* test : kTests)
    for (std::size_t k : {5u, 6u})
      for (int run = 0; run < 100; ++run)
      {
        World w(ring(), test);
        for (std::size_t v = 0; v < k; ++v)
        {
          w.add("v" + std::to_string(v), kRingLoops[v].front());
          std::vector<map_processing::NodeId> nodes;
          for (const char* n : kRingLoops[v])
            nodes.push_back(w.b.id(n));
          ASSERT_TRUE(w.supervisor.setRoute("v" + std::to_string(v), nodes, w.tick()));
        }
        std::size_t most_on_ring = 0;
        const auto result =
          testing::driveToCompletion(w.supervisor, w.ids, rng, w.now,
                                     [&](const Supervisor& s)
                                     {
                                       std::size_t on_ring = 0;
                                       for (VehicleIndex v = 0; v < s.state().vehicleCount(); ++v)
                                       {
                                         const auto& r = w.model.resource(s.state().currentStage(v).resource);
                                         const bool ring_node = r.kind == ResourceKind::Node && r.nodes[0] < 3;
                                         const bool ring_arc = r.kind == ResourceKind::Arc && r.arc < 3;
                                         on_ring += (ring_node || ring_arc) ? 1 : 0;
                                       }
                                       most_on_ring = std::max(most_on_ring, on_ring);
                                     });
        ASSERT_TRUE(result.completed) << test << " k=" << k << " run " << run;
        ASSERT_TRUE(result.violations.empty()) << result.violations.front();
        ASSERT_LE(most_on_ring, 6u);
      }
}

TEST(SupervisorTest, RingAtCapacityTheFillingMoveIsDenied)
{
  for (const char* test : kTests)
  {
    World w(ring(), test);
    for (std::size_t v = 0; v < 6; ++v)
    {
      w.add("v" + std::to_string(v), kRingLoops[v].front());
      std::vector<map_processing::NodeId> nodes;
      for (const char* n : kRingLoops[v])
        nodes.push_back(w.b.id(n));
      ASSERT_TRUE(w.supervisor.setRoute("v" + std::to_string(v), nodes, w.tick()));
    }
    // The filling order of the unsupervised test: somewhere the supervisor must say no.
    std::size_t denied = 0;
    for (std::size_t v : {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 4, 4, 5, 5})
    {
      const std::string id = "v" + std::to_string(v);
      if (w.request(id) == Verdict::Granted)
        w.advance(id);
      else
        ++denied;
    }
    EXPECT_GT(denied, 0u) << test;
    std::mt19937 rng(3);
    const auto result = testing::driveToCompletion(w.supervisor, w.ids, rng, w.now);
    EXPECT_TRUE(result.completed) << test;
  }
}

/// A dead-end spur J - S (room for two on the arc) with docks D0, D1 and D2 off J.
GraphBuilder deadEnd()
{
  GraphBuilder b;
  b.node("J", 0, 0);
  b.node("S", 0, 3, NodeKind::Loading);
  b.node("D0", -3, 0, NodeKind::Dock);
  b.node("D1", 3, 0, NodeKind::Dock);
  b.node("D2", 0, -3, NodeKind::Dock);
  b.arc("J", "S", 2);
  b.arc("J", "D0");
  b.arc("J", "D1");
  b.arc("J", "D2");
  return b;
}

TEST(SupervisorTest, NobodyEntersADeadEndAnotherMustLeaveThrough)
{
  for (const char* test : kTests)
  {
    World w(deadEnd(), test);
    w.add("first", "D0");
    w.add("second", "D1");
    ASSERT_TRUE(w.route("first", {"D0", "J", "S", "J", "D0"}));
    ASSERT_TRUE(w.route("second", {"D1", "J", "S", "J", "D1"}));
    w.driveTo("first", "S");
    ASSERT_EQ(w.request("second"), Verdict::Granted);  // onto its dock arc
    w.advance("second");
    EXPECT_EQ(w.request("second"), Verdict::Unsafe) << test;  // J, the spur's mouth, would shut "first" in
    // "first" comes out; the mouth is given to "second" only once "first" is through it.
    ASSERT_EQ(w.request("first"), Verdict::Granted);  // onto the spur, outward
    w.advance("first");
    EXPECT_TRUE(w.supervisor.takeGrants().empty());
    ASSERT_EQ(w.request("first"), Verdict::Granted);  // J
    w.advance("first");
    EXPECT_TRUE(w.supervisor.takeGrants().empty());
    EXPECT_EQ(w.request("second"), Verdict::Occupied);
    ASSERT_EQ(w.request("first"), Verdict::Granted);  // its dock arc
    w.advance("first");
    EXPECT_EQ(w.supervisor.takeGrants(), std::vector<std::string>{"second"});
    std::mt19937 rng(5);
    EXPECT_TRUE(testing::driveToCompletion(w.supervisor, w.ids, rng, w.now).completed);

    for (int run = 0; run < 200; ++run)
    {
      World r(deadEnd(), test);
      r.add("a", "D0");
      r.add("b", "D1");
      r.add("c", "D2");
      ASSERT_TRUE(r.route("a", {"D0", "J", "S", "J", "D0"}));
      ASSERT_TRUE(r.route("b", {"D1", "J", "S", "J", "D1"}));
      ASSERT_TRUE(r.route("c", {"D2", "J", "S", "J", "D2"}));
      const auto result = testing::driveToCompletion(r.supervisor, r.ids, rng, r.now);
      ASSERT_TRUE(result.completed) << test << " run " << run;
      ASSERT_TRUE(result.violations.empty()) << result.violations.front();
    }
  }
}

TEST(SupervisorTest, CrossingCorridors)
{
  std::mt19937 rng(13);
  for (const char* test : kTests)
    for (int run = 0; run < 200; ++run)
    {
      World w(testing::crossingLayout(), test);
      w.add("n", "DN");
      w.add("e", "DE");
      w.add("s", "DS");
      w.add("w", "DW");
      ASSERT_TRUE(w.route("n", {"DN", "N", "X", "S", "X", "N", "DN"}));
      ASSERT_TRUE(w.route("e", {"DE", "E", "X", "W", "X", "E", "DE"}));
      ASSERT_TRUE(w.route("s", {"DS", "S", "X", "N", "X", "S", "DS"}));
      ASSERT_TRUE(w.route("w", {"DW", "W", "X", "E", "X", "W", "DW"}));
      const auto result = testing::driveToCompletion(w.supervisor, w.ids, rng, w.now);
      ASSERT_TRUE(result.completed) << test << " run " << run;
      ASSERT_TRUE(result.violations.empty()) << result.violations.front();
    }
}

TEST(SupervisorTest, ModifiedBankerGrantsWhatTheBankerDeniesAndBothFinish)
{
  std::map<std::string, Verdict> verdicts;
  for (const char* test : kTests)
  {
    World w(testing::squareLayout(), test);
    w.add("v", "DV");
    w.add("w", "DW");
    ASSERT_TRUE(w.route("w", {"DW", "X", "Y", "S", "Y", "X", "DW"}));
    ASSERT_TRUE(w.route("v", {"DV", "U", "X", "Z", "Y", "U", "DV"}));
    w.driveTo("w", "Y", 2);  // back from S, about to take the diagonal to X
    w.driveTo("v", "U");
    ASSERT_EQ(w.request("v"), Verdict::Granted);  // onto U-X
    w.advance("v");
    // X is on w's way and w, at Y, is on v's; but v can go on past X to X-Z, out of w's way.
    verdicts[test] = w.request("v");
    std::mt19937 rng(17);
    const auto result = testing::driveToCompletion(w.supervisor, w.ids, rng, w.now);
    EXPECT_TRUE(result.completed) << test;
    EXPECT_TRUE(result.violations.empty());
  }
  EXPECT_EQ(verdicts["banker"], Verdict::Unsafe);
  EXPECT_EQ(verdicts["modified_banker"], Verdict::Granted);
}

TEST(SupervisorTest, WaitingVehiclesAreServedOldestFirst)
{
  for (const char* test : kTests)
  {
    World w(testing::crossingLayout(), test);
    w.add("holder", "DW");
    w.add("older", "DN");
    w.add("younger", "DS");
    ASSERT_TRUE(w.route("holder", {"DW", "W", "X", "E", "X", "W", "DW"}));
    ASSERT_TRUE(w.route("older", {"DN", "N", "X", "N", "DN"}));
    ASSERT_TRUE(w.route("younger", {"DS", "S", "X", "S", "DS"}));
    w.driveTo("holder", "X");
    w.driveTo("older", "N");
    w.driveTo("younger", "S");
    w.driveTo("older", "N");
    ASSERT_EQ(w.request("older"), Verdict::Granted);  // N-X
    w.advance("older");
    ASSERT_EQ(w.request("younger"), Verdict::Granted);  // S-X
    w.advance("younger");
    const double older_since = w.now + 1;
    EXPECT_EQ(w.request("older"), Verdict::Occupied);
    EXPECT_EQ(w.request("younger"), Verdict::Occupied);
    EXPECT_EQ(w.request("older"), Verdict::Occupied);  // asking again keeps its place
    EXPECT_EQ(w.supervisor.waiting(), (std::vector<std::string>{"older", "younger"}));
    ASSERT_EQ(w.request("holder"), Verdict::Granted);  // X-E
    w.advance("holder");                               // X is free
    const double freed = w.now;
    EXPECT_EQ(w.supervisor.waiting(), std::vector<std::string>{"younger"}) << test;
    EXPECT_TRUE(w.supervisor.inTransition("older"));
    EXPECT_EQ(w.request("older"), Verdict::Granted);  // asking before being told is told
    EXPECT_TRUE(w.supervisor.takeGrants().empty());
    EXPECT_EQ(w.request("older"), Verdict::InTransition);
    const VehicleMetrics m = w.supervisor.metrics("older", freed);
    EXPECT_DOUBLE_EQ(m.longest_wait_s, freed - older_since);
    EXPECT_EQ(m.waits, 1u);
    EXPECT_EQ(m.denials, 2u);
    std::mt19937 rng(19);
    EXPECT_TRUE(testing::driveToCompletion(w.supervisor, w.ids, rng, w.now).completed);
  }
}

TEST(SupervisorTest, OfflineVehicleBlocksOnlyThoseItIsInTheWayOf)
{
  for (const char* test : kTests)
  {
    World w(corridor(), test);
    w.add("broken", "D0");
    w.add("through", "D1");
    w.add("local", "D3");
    ASSERT_TRUE(w.route("broken", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
    w.driveTo("broken", "C");
    ASSERT_TRUE(w.route("through", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));  // from its parking
    w.supervisor.setOnline("broken", false, w.tick());
    EXPECT_EQ(w.request("broken"), Verdict::Offline);
    EXPECT_EQ(w.request("through"), Verdict::Blocked) << test;
    EXPECT_EQ(w.supervisor.waiting(), std::vector<std::string>{"through"});
    EXPECT_EQ(w.supervisor.waitReason("through"), Verdict::Blocked);
    // Work out of the broken vehicle's way goes on.
    ASSERT_TRUE(w.route("local", {"D3", "J1", "S1", "J1", "D3"}));
    w.driveTo("local", "S1");
    // No new route through it is accepted; a route around it (here: stay home) frees the blocked vehicle.
    EXPECT_FALSE(w.route("through", {"D1", "J1", "C", "J0", "D0", "J0", "C", "J1", "D1"}));
    EXPECT_FALSE(w.route("through", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
    ASSERT_TRUE(w.route("through", {"D1"}));
    EXPECT_TRUE(w.supervisor.waiting().empty());
    w.supervisor.setOnline("broken", true, w.tick());
    ASSERT_TRUE(w.route("through", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
    std::mt19937 rng(23);
    const auto result = testing::driveToCompletion(w.supervisor, w.ids, rng, w.now);
    EXPECT_TRUE(result.completed) << test;
    EXPECT_TRUE(result.violations.empty());
    EXPECT_GT(w.supervisor.metrics("broken", w.now).offline_s, 0.0);
  }
}

TEST(SupervisorTest, BlockedVehiclesGoOnWhenTheFaultClears)
{
  for (const char* test : kTests)
  {
    World w(corridor(), test);
    w.add("broken", "D0");
    w.add("through", "D1");
    ASSERT_TRUE(w.route("broken", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
    w.driveTo("broken", "C");
    ASSERT_TRUE(w.route("through", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
    w.supervisor.setOnline("broken", false, w.tick());
    EXPECT_EQ(w.request("through"), Verdict::Blocked);
    w.supervisor.setOnline("broken", true, w.tick());
    EXPECT_EQ(w.supervisor.takeGrants(), std::vector<std::string>{"through"}) << test;  // onto its dock arc
    std::mt19937 rng(31);
    EXPECT_TRUE(testing::driveToCompletion(w.supervisor, w.ids, rng, w.now).completed);
  }
}

TEST(SupervisorTest, ABrokenDownVehicleIsAnObstacleForGoodThatRoutesGoRound)
{
  for (const char* test : {"banker", "modified_banker", "lookahead", "tpg"})
  {
    SCOPED_TRACE(test);
    World w(corridor(), test);
    w.add("broken", "D0");
    w.add("through", "D1");
    w.add("local", "D3");
    ASSERT_TRUE(w.route("broken", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
    w.driveTo("broken", "C");
    // It breaks down in transition onto the arc C-J1: its body covers both, for good.
    ASSERT_EQ(w.request("broken"), Verdict::Granted);
    const VehicleIndex b = w.supervisor.index("broken");
    const ResourceId c = w.model.nodeResource(w.b.id("C"));
    const ResourceId arc = w.supervisor.state().currentStage(b).resource;
    ASSERT_TRUE(w.model.isArc(arc));
    w.supervisor.retire("broken", w.tick());
    const FleetState& s = w.supervisor.state();
    EXPECT_TRUE(w.supervisor.retired("broken"));
    EXPECT_TRUE(w.supervisor.routeDone("broken"));
    EXPECT_EQ(w.request("broken"), Verdict::Offline);
    EXPECT_THROW(w.advance("broken"), std::logic_error);
    w.supervisor.setOnline("broken", true, w.tick());  // a link coming back does not revive it
    EXPECT_FALSE(s.online(b));
    EXPECT_EQ(s.parkingOwner(c), b);
    EXPECT_EQ(s.parkingOwner(arc), b);
    EXPECT_EQ(s.parkingOwner(w.model.nodeResource(w.b.id("D0"))), kNoVehicle);
    EXPECT_EQ(s.holders(c), 1u);  // the safety tests see it on both
    EXPECT_EQ(s.holders(arc), 1u);
    EXPECT_TRUE(w.supervisor.invariantViolations().empty());
    // No route through what it covers is accepted; work round it goes on to the end.
    EXPECT_FALSE(w.route("through", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
    ASSERT_TRUE(w.route("through", {"D1", "J1", "S1", "J1", "D1"}));
    ASSERT_TRUE(w.route("local", {"D3", "J1", "S1", "J1", "D3"}));
    std::mt19937 rng(41);
    const auto result = testing::driveToCompletion(w.supervisor, {"through", "local"}, rng, w.now);
    EXPECT_TRUE(result.completed);
    EXPECT_TRUE(result.violations.empty());
    EXPECT_TRUE(w.supervisor.routeDone("through") && w.supervisor.routeDone("local"));
  }
}

TEST(SupervisorTest, RoutesAreCheckedBeforeTheyAreAccepted)
{
  World w(corridor(), "modified_banker");
  w.add("east", "D0");
  w.add("west", "D1");
  EXPECT_THROW(w.route("east", {"J0", "C", "J0", "D0"}), std::invalid_argument);  // not where it is
  EXPECT_THROW(w.route("east", {"D0", "J0", "S0"}), std::invalid_argument);       // not back to its parking
  EXPECT_THROW(w.route("nobody", {"D0"}), std::invalid_argument);
  EXPECT_FALSE(w.route("east", {"D0", "J0", "C", "J1", "D1", "J1", "C", "J0", "D0"}));  // through west's parking
  ASSERT_TRUE(w.route("east", {"D0", "J0", "C", "J1", "S1", "J1", "C", "J0", "D0"}));
  ASSERT_TRUE(w.route("west", {"D1", "J1", "S1", "J1", "D1"}));
  w.driveTo("west", "S1");
  w.driveTo("east", "C");
  EXPECT_EQ(w.supervisor.position("east"), w.b.id("C"));
  // West, loading at S1, may not be sent through the corridor: east, coming, needs S1.
  EXPECT_FALSE(w.route("west", {"S1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
  EXPECT_EQ(w.supervisor.state().route(w.supervisor.index("west")).size(), 9u);  // old route kept, as it was
  EXPECT_EQ(w.supervisor.state().stageIndex(w.supervisor.index("west")), 4u);
  // Rerouting mid-arc: the new route starts where the arc is left.
  ASSERT_EQ(w.request("east"), Verdict::Granted);  // onto C-J1
  EXPECT_EQ(w.supervisor.position("east"), w.b.id("J1"));
  EXPECT_THROW(w.route("east", {"C", "J0", "D0"}), std::invalid_argument);
  EXPECT_TRUE(w.route("east", {"J1", "C", "J0", "D0"}));  // turn back at J1
  EXPECT_THROW(w.advance("west"), std::logic_error);
  EXPECT_THROW(w.supervisor.request("east", 0.0), std::invalid_argument);  // time went back
  EXPECT_THROW(w.supervisor.addVehicle("east", w.b.id("D2"), w.tick()), std::invalid_argument);
  EXPECT_THROW(w.supervisor.addVehicle("third", w.b.id("J0"), w.tick()), std::invalid_argument);  // on a route
  std::mt19937 rng(29);
  EXPECT_TRUE(testing::driveToCompletion(w.supervisor, w.ids, rng, w.now).completed);
}

TEST(SupervisorTest, UnderPlansARouteMayEndWhereTheVehicleRestsInsteadOfItsDock)
{
  World w(corridor(), "tpg");
  w.add("east", "D0");
  w.add("west", "D1");
  const VehicleIndex east = w.supervisor.index("east");
  const ResourceId s1 = w.model.nodeResource(w.b.id("S1"));
  // East works at S0 and rests at S1: S1 is its parking now, which nobody else may use.
  ASSERT_TRUE(w.route("east", {"D0", "J0", "S0", "J0", "C", "J1", "S1"}));
  EXPECT_EQ(w.supervisor.state().parking(east), s1);
  EXPECT_EQ(w.supervisor.state().parkingOwner(s1), east);
  EXPECT_EQ(w.supervisor.state().home(east), w.model.nodeResource(w.b.id("D0")));
  EXPECT_FALSE(w.route("west", {"D1", "J1", "S1", "J1", "D1"}));
  // Not at another's dock, nor at a place on another's way.
  EXPECT_THROW(w.route("east", {"D0", "J0", "C", "J1", "D1"}), std::invalid_argument);
  ASSERT_TRUE(w.route("west", {"D1", "J1", "C", "J0", "S0", "J0", "C", "J1", "D1"}));
  EXPECT_FALSE(w.route("east", {"D0", "J0", "S0"}));
  EXPECT_EQ(w.supervisor.state().parking(east), s1);  // a refused route changes nothing
  w.driveTo("east", "S1");
  EXPECT_TRUE(w.supervisor.routeDone("east"));
  EXPECT_TRUE(w.supervisor.invariantViolations().empty());
  // Sent home from its rest: S1 is free again.
  ASSERT_TRUE(w.route("east", {"S1", "J1", "C", "J0", "D0"}));
  EXPECT_EQ(w.supervisor.state().parkingOwner(s1), kNoVehicle);
  EXPECT_EQ(w.supervisor.state().parking(east), w.supervisor.state().home(east));
  std::mt19937 rng(31);
  EXPECT_TRUE(testing::driveToCompletion(w.supervisor, w.ids, rng, w.now).completed);
}

TEST(SupervisorTest, TheSafetyTestsKeepEveryVehicleParkedAtItsDock)
{
  World w(corridor(), "banker");
  w.add("east", "D0");
  EXPECT_THROW(w.route("east", {"D0", "J0", "S0"}), std::invalid_argument);
}

TEST(SupervisorTest, MetricsSplitIdleMovingAndWaiting)
{
  World w(deadEnd(), "banker");
  w.supervisor.addVehicle("a", w.b.id("D0"), 0.0);
  w.supervisor.addVehicle("b", w.b.id("D1"), 0.0);
  ASSERT_TRUE(w.supervisor.setRoute("a", w.b.path({"D0", "J", "S", "J", "D0"}), 10.0));
  ASSERT_TRUE(w.supervisor.setRoute("b", w.b.path({"D1", "J", "S", "J", "D1"}), 10.0));
  double t = 10.0;
  for (int i = 0; i < 4; ++i)  // a: dock arc, J, spur, S
  {
    ASSERT_EQ(w.supervisor.request("a", t += 1), Verdict::Granted);
    w.supervisor.advance("a", t += 1);
  }
  ASSERT_EQ(w.supervisor.request("b", 20.0), Verdict::Granted);
  w.supervisor.advance("b", 21.0);
  EXPECT_EQ(w.supervisor.request("b", 22.0), Verdict::Unsafe);
  VehicleMetrics b = w.supervisor.metrics("b", 30.0);
  EXPECT_DOUBLE_EQ(b.idle_s, 10.0);
  EXPECT_DOUBLE_EQ(b.moving_s, 12.0);
  EXPECT_DOUBLE_EQ(b.waiting_s, 8.0);
  EXPECT_EQ(b.grants, 1u);
  EXPECT_EQ(b.denials, 1u);
  t = 30.0;
  while (!w.supervisor.routeDone("a") || w.supervisor.inTransition("a"))
  {
    if (!w.supervisor.inTransition("a"))
    {
      ASSERT_EQ(w.supervisor.request("a", t += 1), Verdict::Granted);
    }
    w.supervisor.advance("a", t += 1);
  }
  const VehicleMetrics a = w.supervisor.metrics("a", 50.0);
  EXPECT_DOUBLE_EQ(a.idle_s, 10.0 + (50.0 - t));
  EXPECT_DOUBLE_EQ(a.moving_s, t - 10.0);
  EXPECT_DOUBLE_EQ(a.waiting_s, 0.0);
  b = w.supervisor.metrics("b", 50.0);
  EXPECT_GT(b.moving_s, 12.0);  // granted by a re-check on the way out of a
  EXPECT_LT(b.waiting_s, 20.0);
}

}  // namespace
}  // namespace task_scheduler
