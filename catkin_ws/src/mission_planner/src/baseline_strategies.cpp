// The baselines the paper compared against: greedy (nearest first), cyclic, max_demand.
// All three dispatch idle vehicles only and never plan for busy ones.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mission_planner/linear_assignment.h"
#include "mission_planner/strategies.h"

namespace mission_planner
{
namespace
{
bool allowed(const AssignmentProblem& problem, std::size_t vehicle, std::size_t mission)
{
  return std::isfinite(problem.costs()(vehicle, mission));
}

class GreedyStrategy : public AssignmentStrategy
{
public:
  std::string name() const override { return "greedy"; }
  Decision assign(const AssignmentProblem& problem) override
  {
    CostMatrix idle_costs = problem.costs();
    for (std::size_t i = 0; i < problem.vehicles().size(); ++i)
      if (!problem.vehicles()[i].idle)
        for (std::size_t k = 0; k < idle_costs.cols(); ++k)
          idle_costs(i, k) = CostMatrix::kForbidden;
    return solveGreedy(idle_costs).row_to_col;
  }
};

/// Missions of the problem keyed by (pallet type, truck), lowest id first.
std::map<std::pair<std::string, std::string>, std::set<std::size_t>> missionsByRoute(const AssignmentProblem& problem)
{
  std::map<std::pair<std::string, std::string>, std::set<std::size_t>> routes;
  for (std::size_t k = 0; k < problem.missions().size(); ++k)
  {
    const Mission& mission = problem.plan().missions.at(problem.missions()[k]);
    routes[{mission.pallet_type, mission.truck}].insert(k);
  }
  return routes;
}

class CyclicStrategy : public AssignmentStrategy
{
public:
  std::string name() const override { return "cyclic"; }
  Decision assign(const AssignmentProblem& problem) override
  {
    Decision decision(problem.vehicles().size(), -1);
    auto routes = missionsByRoute(problem);
    for (std::size_t i = 0; i < decision.size(); ++i)
    {
      if (!problem.vehicles()[i].idle || routes.empty())
        continue;
      // The next (input, output) combination after the last one served, wrapping around.
      auto it = routes.upper_bound(last_);
      for (std::size_t tried = 0; tried < routes.size(); ++tried, ++it)
      {
        if (it == routes.end())
          it = routes.begin();
        const auto mission =
          std::find_if(it->second.begin(), it->second.end(), [&](std::size_t k) { return allowed(problem, i, k); });
        if (mission == it->second.end())
          continue;
        decision[i] = static_cast<int>(*mission);
        last_ = it->first;
        it->second.erase(mission);
        if (it->second.empty())
          routes.erase(it);
        break;
      }
    }
    return decision;
  }

private:
  std::pair<std::string, std::string> last_;
};

class MaxDemandStrategy : public AssignmentStrategy
{
public:
  std::string name() const override { return "max_demand"; }
  Decision assign(const AssignmentProblem& problem) override
  {
    Decision decision(problem.vehicles().size(), -1);
    std::map<std::string, std::set<std::size_t>> by_type;
    for (std::size_t k = 0; k < problem.missions().size(); ++k)
      by_type[problem.plan().missions.at(problem.missions()[k]).pallet_type].insert(k);
    for (std::size_t i = 0; i < decision.size(); ++i)
    {
      if (!problem.vehicles()[i].idle)
        continue;
      // The loading station with the most requested pallets; ties to the first type by name.
      std::map<std::string, std::set<std::size_t>>::iterator best = by_type.end();
      std::size_t best_mission = 0;
      for (auto it = by_type.begin(); it != by_type.end(); ++it)
      {
        if (best != by_type.end() && it->second.size() <= best->second.size())
          continue;
        for (std::size_t k : it->second)
          if (allowed(problem, i, k))
          {
            best = it;
            best_mission = k;
            break;
          }
      }
      if (best == by_type.end())
        continue;
      decision[i] = static_cast<int>(best_mission);
      best->second.erase(best_mission);
      if (best->second.empty())
        by_type.erase(best);
    }
    return decision;
  }
};

}  // namespace

std::unique_ptr<AssignmentStrategy> makeGreedyStrategy()
{
  return std::make_unique<GreedyStrategy>();
}

std::unique_ptr<AssignmentStrategy> makeCyclicStrategy()
{
  return std::make_unique<CyclicStrategy>();
}

std::unique_ptr<AssignmentStrategy> makeMaxDemandStrategy()
{
  return std::make_unique<MaxDemandStrategy>();
}

}  // namespace mission_planner
