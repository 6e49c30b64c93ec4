#include "task_scheduler/tpg_rule.h"

#include <algorithm>
#include <stdexcept>

namespace task_scheduler
{
void TpgRule::addVehicle(const FleetState& state, VehicleIndex v, double now)
{
  if (v != graph_.vehicleCount())
    throw std::logic_error("TpgRule: vehicles must be added in order");
  graph_.addVehicle(state.parking(v), now);
}

bool TpgRule::acceptRoute(FleetState& state, VehicleIndex v, const std::vector<PlannedStage>* plan, double now)
{
  const std::vector<Stage>& route = state.route(v);
  std::vector<Stage> stages(route.begin() + 1, route.end());
  if (plan == nullptr)
    return graph_.commitLast(v, stages);
  if (plan->size() != stages.size())
    throw std::invalid_argument("TpgRule: the plan has " + std::to_string(plan->size()) + " stages, the route " +
                                std::to_string(stages.size()));
  for (std::size_t i = 0; i < stages.size(); ++i)
    if ((*plan)[i].stage != stages[i])
      throw std::invalid_argument("TpgRule: stage " + std::to_string(i + 1) + " of the plan is not the route's");
  // Placed stages need no predictions; the others go by time among the predicted visits.
  const bool placed = std::all_of(plan->begin(), plan->end(), [](const PlannedStage& p) { return p.placed; });
  return graph_.commit(v, *plan, placed ? PlanGraph::Prediction() : graph_.predict(now));
}

Verdict TpgRule::decide(FleetState&, VehicleIndex v, double now)
{
  const Verdict verdict = graph_.orderCheck(v);
  if (verdict == Verdict::OutOfOrder && graph_.promote(v, now))
    return graph_.orderCheck(v);
  return verdict;
}

void TpgRule::entered(const FleetState&, VehicleIndex v, double now)
{
  graph_.entered(v, now);
}

void TpgRule::left(const FleetState&, VehicleIndex v)
{
  graph_.left(v);
}

void TpgRule::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  finishable.assign(state.vehicleCount(), 1);
}

}  // namespace task_scheduler
