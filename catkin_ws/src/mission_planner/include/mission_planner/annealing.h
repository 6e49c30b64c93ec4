#pragma once
/// Simulated annealing on the overlap cost (paper Section V.B), started from a given decision.
#include <cstdint>

#include "mission_planner/assignment_problem.h"

namespace mission_planner
{
struct AnnealingParams
{
  double temperature = 5800.0;  ///< T at the start
  double cooling = 0.6;         ///< T <- cooling * T after every iteration
  int iterations = 10;          ///< I_max
  std::uint32_t seed = 1;
};

/// Neighbours: give one vehicle a mission no one has, or swap two vehicles' missions; worse
/// neighbours are accepted with probability exp(-delta / T). Returns the best decision seen, so
/// never one with a higher overlapCost than start. Deterministic for a seed.
Decision anneal(const AssignmentProblem& problem, const Decision& start, const AnnealingParams& params);

}  // namespace mission_planner
