#include "mission_planner/assignment_strategy.h"

#include <algorithm>
#include <limits>
#include <map>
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
  const TimeCosts* time = problem.timeCosts();
  const double per_metre = time ? 1.0 / time->speed : 1.0;
  double total = totalCost(problem, decision);
  for (std::size_t i = 0; i < decision.size(); ++i)
    for (std::size_t j = i + 1; j < decision.size(); ++j)
      if (decision[i] >= 0 && decision[j] >= 0)
        total += 2.0 * per_metre *
                 problem.overlap(problem.route(i, static_cast<std::size_t>(decision[i])),
                                 problem.route(j, static_cast<std::size_t>(decision[j])));
  if (!time)
    return total;
  // In time, pairs sent to one station queue there: each starts when the one before it is served.
  std::map<map_processing::NodeId, std::vector<double>> arrivals;
  for (std::size_t i = 0; i < decision.size(); ++i)
    if (decision[i] >= 0)
    {
      const PairRoute& route = problem.route(i, static_cast<std::size_t>(decision[i]));
      arrivals[route.input].push_back(route.arrive_s);
    }
  for (auto& [station, times] : arrivals)
  {
    std::sort(times.begin(), times.end());
    const auto service = time->service_s.find(station);
    const double each = service == time->service_s.end() ? 0.0 : service->second;
    double free_at = -std::numeric_limits<double>::infinity();
    for (double arrive : times)
    {
      const double start = std::max(arrive, free_at);
      total += start - arrive;
      free_at = start + each;
    }
  }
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
