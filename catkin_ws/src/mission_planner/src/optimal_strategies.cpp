// munkres and munkres_sa: the optimal assignment, and its refinement against route overlap.
#include "mission_planner/linear_assignment.h"
#include "mission_planner/strategies.h"

namespace mission_planner
{
namespace
{
Decision munkresDecision(const AssignmentProblem& problem)
{
  const AssignmentSolution solution = solveMunkres(problem.costs());
  return solution.row_to_col;
}

class MunkresStrategy : public AssignmentStrategy
{
public:
  std::string name() const override { return "munkres"; }
  Decision assign(const AssignmentProblem& problem) override { return munkresDecision(problem); }
};

class MunkresAnnealingStrategy : public AssignmentStrategy
{
public:
  explicit MunkresAnnealingStrategy(const AnnealingParams& params) : params_(params) {}
  std::string name() const override { return "munkres_sa"; }
  Decision assign(const AssignmentProblem& problem) override
  {
    AnnealingParams params = params_;
    params.seed += calls_++;  // a fresh but reproducible stream per decision
    return anneal(problem, munkresDecision(problem), params);
  }

private:
  AnnealingParams params_;
  std::uint32_t calls_ = 0;
};

}  // namespace

std::unique_ptr<AssignmentStrategy> makeMunkresStrategy()
{
  return std::make_unique<MunkresStrategy>();
}

std::unique_ptr<AssignmentStrategy> makeMunkresAnnealingStrategy(const AnnealingParams& params)
{
  return std::make_unique<MunkresAnnealingStrategy>(params);
}

}  // namespace mission_planner
