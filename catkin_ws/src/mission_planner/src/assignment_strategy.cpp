#include "mission_planner/assignment_strategy.h"

#include <stdexcept>

#include "mission_planner/strategies.h"

namespace mission_planner
{
double totalCost(const AssignmentProblem& problem, const Decision& decision)
{
  double total = 0.0;
  for (std::size_t i = 0; i < decision.size(); ++i)
    if (decision[i] >= 0)
      total += problem.costs()(i, static_cast<std::size_t>(decision[i]));
  return total;
}

double overlapCost(const AssignmentProblem& problem, const Decision& decision)
{
  double total = totalCost(problem, decision);
  for (std::size_t i = 0; i < decision.size(); ++i)
    for (std::size_t j = i + 1; j < decision.size(); ++j)
      if (decision[i] >= 0 && decision[j] >= 0)
        total += 2.0 * problem.overlap(problem.route(i, static_cast<std::size_t>(decision[i])),
                                       problem.route(j, static_cast<std::size_t>(decision[j])));
  return total;
}

std::unique_ptr<AssignmentStrategy> makeStrategy(const PlannerParams& params)
{
  if (params.method == "munkres")
    return makeMunkresStrategy();
  if (params.method == "munkres_sa")
  {
    AnnealingParams annealing;
    annealing.temperature = params.sa_temperature;
    annealing.cooling = params.sa_cooling;
    annealing.iterations = params.sa_iterations;
    annealing.seed = static_cast<std::uint32_t>(params.seed);
    return makeMunkresAnnealingStrategy(annealing);
  }
  if (params.method == "greedy")
    return makeGreedyStrategy();
  if (params.method == "cyclic")
    return makeCyclicStrategy();
  if (params.method == "max_demand")
    return makeMaxDemandStrategy();
  throw std::invalid_argument("method: unknown assignment method '" + params.method +
                              "' (munkres, munkres_sa, cyclic, max_demand, greedy)");
}

}  // namespace mission_planner
