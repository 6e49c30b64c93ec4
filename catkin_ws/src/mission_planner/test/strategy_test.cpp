#include <gtest/gtest.h>

#include <random>

#include "mission_planner/annealing.h"
#include "mission_planner/linear_assignment.h"
#include "mission_planner/strategies.h"
#include "test_maps.h"

namespace mission_planner
{
namespace
{
using map_processing::NodeId;

std::vector<VehicleStatus> idleAtDocks(const map_processing::LaneGraph& graph)
{
  std::vector<VehicleStatus> vehicles;
  for (NodeId dock : graph.stations(map_processing::NodeKind::Dock))
    vehicles.push_back({graph.node(dock).name, dock, 0.0, true});
  return vehicles;
}

std::vector<MissionId> allMissions(const MissionPlan& plan)
{
  std::vector<MissionId> ids;
  for (const Mission& m : plan.missions)
    ids.push_back(m.id);
  return ids;
}

/// Every idle vehicle gets at most one mission, every mission at most one vehicle, no forbidden pair.
void expectValid(const AssignmentProblem& problem, const Decision& decision)
{
  ASSERT_EQ(decision.size(), problem.vehicles().size());
  std::vector<int> taken(problem.missions().size(), 0);
  for (std::size_t i = 0; i < decision.size(); ++i)
  {
    if (decision[i] < 0)
      continue;
    ASSERT_LT(decision[i], static_cast<int>(problem.missions().size()));
    EXPECT_TRUE(std::isfinite(problem.costs()(i, decision[i])));
    EXPECT_EQ(++taken[decision[i]], 1);
  }
}

TEST(AssignmentProblemTest, CostIsDockToLoadingToTruck)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  const AssignmentProblem problem(graph, plan, idleAtDocks(graph), allMissions(plan));
  for (std::size_t i = 0; i < problem.vehicles().size(); ++i)
    for (std::size_t k = 0; k < problem.missions().size(); ++k)
    {
      const Mission& m = plan.missions[problem.missions()[k]];
      const NodeId loading = graph.findStation("Loading-" + m.pallet_type);
      const NodeId truck = graph.findStation(m.truck);
      const double expected =
        graph.shortestPath(problem.vehicles()[i].from, loading).length + graph.shortestPath(loading, truck).length;
      EXPECT_NEAR(problem.costs()(i, k), expected, 1e-9);
      EXPECT_EQ(problem.route(i, k).input, loading);
      EXPECT_FALSE(problem.route(i, k).arcs.empty());
    }
}

TEST(AssignmentProblemTest, BusyVehiclesStartFromTheirMissionsEnd)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  std::vector<VehicleStatus> vehicles = idleAtDocks(graph);
  vehicles[0] = {"busy", graph.findStation("Truck-1"), 12.5, false};
  const AssignmentProblem problem(graph, plan, vehicles, allMissions(plan));
  const Mission& m = plan.missions[problem.missions()[0]];
  const NodeId loading = graph.findStation("Loading-" + m.pallet_type);
  EXPECT_NEAR(problem.costs()(0, 0),
              12.5 + graph.shortestPath(graph.findStation("Truck-1"), loading).length +
                graph.shortestPath(loading, graph.findStation(m.truck)).length,
              1e-9);
}

TEST(StrategyTest, FactoryKnowsEveryMethod)
{
  for (const char* method : {"munkres", "munkres_sa", "cyclic", "max_demand", "greedy"})
  {
    PlannerParams params;
    params.method = method;
    EXPECT_EQ(makeStrategy(params)->name(), method);
  }
  PlannerParams bad;
  bad.method = "random";
  EXPECT_THROW(makeStrategy(bad), std::invalid_argument);
}

TEST(StrategyTest, MunkresIsOptimalOnTheMap)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s2");
  const AssignmentProblem problem(graph, plan, idleAtDocks(graph), allMissions(plan));
  const Decision decision = makeMunkresStrategy()->assign(problem);
  expectValid(problem, decision);
  EXPECT_NEAR(totalCost(problem, decision), solveMunkres(problem.costs()).total, 1e-9);
  EXPECT_EQ(std::count_if(decision.begin(), decision.end(), [](int k) { return k >= 0; }), 4);
}

TEST(StrategyTest, AnnealingNeverReturnsWorseThanItsStartAndIsDeterministic)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    // Random subsets of missions and random starts (not only Munkres) stress the acceptance rule.
    std::vector<MissionId> missions = allMissions(plan);
    std::shuffle(missions.begin(), missions.end(), rng);
    missions.resize(1 + trial % missions.size());
    const AssignmentProblem problem(graph, plan, idleAtDocks(graph), missions);
    Decision start = solveMunkres(problem.costs()).row_to_col;
    if (trial % 2)
      std::shuffle(start.begin(), start.end(), rng);
    AnnealingParams params;
    params.seed = static_cast<std::uint32_t>(trial);
    params.iterations = 50;
    const Decision result = anneal(problem, start, params);
    expectValid(problem, result);
    EXPECT_LE(overlapCost(problem, result), overlapCost(problem, start) + 1e-9);
    EXPECT_EQ(result, anneal(problem, start, params));
  }
}

TEST(StrategyTest, AnnealingTradesDistanceForLessOverlap)
{
  // Two vehicles side by side, two missions: the shortest total sends both down one corridor
  // to the same place; annealing, penalising the shared corridor, is allowed to prefer otherwise
  // and must never end above its start.
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  const AssignmentProblem problem(graph, plan, idleAtDocks(graph), allMissions(plan));
  AnnealingParams params;
  params.iterations = 200;
  const Decision start = solveMunkres(problem.costs()).row_to_col;
  const Decision result = anneal(problem, start, params);
  EXPECT_LE(overlapCost(problem, result), overlapCost(problem, start));
  EXPECT_GE(totalCost(problem, result), totalCost(problem, start) - 1e-9);  // Munkres is the distance optimum
}

TEST(StrategyTest, BaselinesDispatchIdleVehiclesOnly)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  std::vector<VehicleStatus> vehicles = idleAtDocks(graph);
  vehicles[1].idle = false;
  const AssignmentProblem problem(graph, plan, vehicles, allMissions(plan));
  for (const char* method : {"cyclic", "max_demand", "greedy"})
  {
    PlannerParams params;
    params.method = method;
    const Decision decision = makeStrategy(params)->assign(problem);
    expectValid(problem, decision);
    EXPECT_EQ(decision[1], -1) << method;
    EXPECT_GE(decision[0], 0) << method;
  }
}

TEST(StrategyTest, MaxDemandTakesTheMostRequestedTypeFirst)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");  // A: 5, B: 4, C: 3
  std::vector<VehicleStatus> vehicles = idleAtDocks(graph);
  vehicles.resize(1);
  const AssignmentProblem problem(graph, plan, vehicles, allMissions(plan));
  const Decision decision = makeMaxDemandStrategy()->assign(problem);
  EXPECT_EQ(plan.missions[problem.missions()[decision[0]]].pallet_type, "A");
}

TEST(StrategyTest, CyclicVisitsEveryStationCombination)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  std::vector<VehicleStatus> vehicles = idleAtDocks(graph);
  const AssignmentProblem problem(graph, plan, vehicles, allMissions(plan));
  const Decision decision = makeCyclicStrategy()->assign(problem);
  std::set<std::pair<std::string, std::string>> combinations;
  for (int k : decision)
  {
    ASSERT_GE(k, 0);
    const Mission& m = plan.missions[problem.missions()[k]];
    combinations.insert({m.pallet_type, m.truck});
  }
  EXPECT_EQ(combinations.size(), 4u);  // four vehicles, four different combinations in turn
}

TEST(AssignmentProblemTest, ASlowVehiclesDrivingCountsByItsPace)
{
  const auto& graph = vmac2011();
  const MissionPlan plan = scenarioPlan("s1");
  std::vector<VehicleStatus> vehicles = idleAtDocks(graph);
  const AssignmentProblem usual(graph, plan, vehicles, allMissions(plan));
  vehicles[0].pace = 2.0;
  const AssignmentProblem slow(graph, plan, vehicles, allMissions(plan));
  TimeCosts time;
  const AssignmentProblem timed_usual(graph, plan, idleAtDocks(graph), allMissions(plan), &time);
  const AssignmentProblem timed_slow(graph, plan, vehicles, allMissions(plan), &time);
  for (std::size_t k = 0; k < usual.missions().size(); ++k)
  {
    EXPECT_NEAR(slow.costs()(0, k), 2.0 * usual.costs()(0, k), 1e-9);
    EXPECT_NEAR(slow.costs()(1, k), usual.costs()(1, k), 1e-9);
    // In time the lifts take as long as ever: only the driving doubles.
    const double driving = timed_usual.costs()(0, k) - 2.0 * time.lift_s;
    EXPECT_NEAR(timed_slow.costs()(0, k), 2.0 * driving + 2.0 * time.lift_s, 1e-9);
  }
}

TEST(AssignmentProblemTest, PacesAreAgainstTheFleetsUsualAndOnlyForTheClearlySlow)
{
  const auto vehicle = [](double driven_m, double moving_s)
  {
    VehicleStatus v;
    v.driven_m = driven_m;
    v.moving_s = moving_s;
    return v;
  };
  // Moving seconds per metre 2, 2.5 (lifts and turns: not slow), 2, 4 (half speed), 2, 20 (capped), and one that
  // has not driven enough to tell.
  std::vector<VehicleStatus> fleet = {vehicle(100, 200), vehicle(100, 250), vehicle(100, 200), vehicle(50, 200),
                                      vehicle(60, 120),  vehicle(40, 800),  vehicle(10, 100)};
  weighPaces(fleet);
  EXPECT_DOUBLE_EQ(fleet[0].pace, 1.0);
  EXPECT_DOUBLE_EQ(fleet[1].pace, 1.0);
  EXPECT_DOUBLE_EQ(fleet[2].pace, 1.0);
  EXPECT_DOUBLE_EQ(fleet[3].pace, 2.0);
  EXPECT_DOUBLE_EQ(fleet[4].pace, 1.0);
  EXPECT_DOUBLE_EQ(fleet[5].pace, 4.0);
  EXPECT_DOUBLE_EQ(fleet[6].pace, 1.0);
  // Of two, the faster is the usual one; a fleet that has not driven yet is all usual.
  std::vector<VehicleStatus> two = {vehicle(100, 400), vehicle(100, 200)};
  weighPaces(two);
  EXPECT_DOUBLE_EQ(two[0].pace, 2.0);
  EXPECT_DOUBLE_EQ(two[1].pace, 1.0);
  std::vector<VehicleStatus> fresh = {vehicle(0, 0), vehicle(0, 0)};
  weighPaces(fresh);
  EXPECT_DOUBLE_EQ(fresh[0].pace, 1.0);
}

}  // namespace
}  // namespace mission_planner
