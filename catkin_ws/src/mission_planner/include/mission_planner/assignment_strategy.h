#pragma once
/// Mission assignment strategies behind one small interface (nav_core style), chosen by name.
#include <memory>
#include <string>

#include "mission_planner/assignment_problem.h"
#include "mission_planner/planner_params.h"

namespace mission_planner
{
class AssignmentStrategy
{
public:
  virtual ~AssignmentStrategy() = default;
  /// The parameter value that selects it.
  virtual std::string name() const = 0;
  /// Pairs vehicles with missions. Busy vehicles may be paired too (they plan ahead); the caller
  /// dispatches only the idle vehicles' pairs (the decision function X_t).
  virtual Decision assign(const AssignmentProblem& problem) = 0;
};

/// munkres | munkres_sa | cyclic | max_demand | greedy.
/// @throws std::invalid_argument naming the method if unknown.
std::unique_ptr<AssignmentStrategy> makeStrategy(const PlannerParams& params);

/// Total cost of a decision including the overlap penalty of Section V.B: each assigned route
/// costs its length plus the length it shares with every other assigned route.
double overlapCost(const AssignmentProblem& problem, const Decision& decision);

/// Plain total length of a decision (the objective of equation (1)).
double totalCost(const AssignmentProblem& problem, const Decision& decision);

}  // namespace mission_planner
