#include "mission_planner/annealing.h"

#include <cmath>
#include <random>

#include "mission_planner/assignment_strategy.h"

namespace mission_planner
{
namespace
{
bool allowed(const AssignmentProblem& problem, std::size_t vehicle, int mission)
{
  return mission < 0 || std::isfinite(problem.costs()(vehicle, static_cast<std::size_t>(mission)));
}

/// One random neighbour of decision, or false if the decision has none.
bool neighbour(const AssignmentProblem& problem, const Decision& decision, std::mt19937& rng, Decision& out)
{
  const std::size_t vehicles = decision.size();
  const std::size_t missions = problem.missions().size();
  std::vector<bool> taken(missions, false);
  for (int m : decision)
    if (m >= 0)
      taken[m] = true;
  std::vector<int> free_missions;
  for (std::size_t m = 0; m < missions; ++m)
    if (!taken[m])
      free_missions.push_back(static_cast<int>(m));
  if (vehicles == 0)
    return false;
  for (int attempt = 0; attempt < 32; ++attempt)
  {
    out = decision;
    const std::size_t a = std::uniform_int_distribution<std::size_t>(0, vehicles - 1)(rng);
    const bool reassign = !free_missions.empty() && decision[a] >= 0 && std::bernoulli_distribution(0.5)(rng);
    if (reassign)
    {
      out[a] = free_missions[std::uniform_int_distribution<std::size_t>(0, free_missions.size() - 1)(rng)];
      if (allowed(problem, a, out[a]))
        return true;
      continue;
    }
    if (vehicles < 2)
      continue;
    std::size_t b = std::uniform_int_distribution<std::size_t>(0, vehicles - 2)(rng);
    b += b >= a;
    if (decision[a] == decision[b])
      continue;
    std::swap(out[a], out[b]);
    if (allowed(problem, a, out[a]) && allowed(problem, b, out[b]))
      return true;
  }
  return false;
}

}  // namespace

Decision anneal(const AssignmentProblem& problem, const Decision& start, const AnnealingParams& params)
{
  std::mt19937 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Decision current = start, best = start, candidate;
  double current_cost = overlapCost(problem, current), best_cost = current_cost;
  double temperature = params.temperature;
  for (int iteration = 0; iteration < params.iterations; ++iteration, temperature *= params.cooling)
  {
    if (!neighbour(problem, current, rng, candidate))
      break;
    const double cost = overlapCost(problem, candidate);
    const double delta = cost - current_cost;
    if (delta < 0.0 || unit(rng) < std::exp(-delta / temperature))
    {
      current = candidate;
      current_cost = cost;
      if (cost < best_cost)
      {
        best = current;
        best_cost = cost;
      }
    }
  }
  return best;
}

}  // namespace mission_planner
