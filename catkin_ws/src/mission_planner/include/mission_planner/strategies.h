#pragma once
/// The concrete assignment strategies; use makeStrategy() to choose one by name.
#include <memory>

#include "mission_planner/annealing.h"
#include "mission_planner/assignment_strategy.h"

namespace mission_planner
{
/// Exact minimum total distance (rectangular Munkres) over all vehicles, busy ones from the end of
/// their current mission.
std::unique_ptr<AssignmentStrategy> makeMunkresStrategy();
/// Munkres, then simulated annealing on the overlap cost (the paper's best).
std::unique_ptr<AssignmentStrategy> makeMunkresAnnealingStrategy(const AnnealingParams& params);
/// Nearest pair first, idle vehicles only.
std::unique_ptr<AssignmentStrategy> makeGreedyStrategy();
/// Round-robin over (loading station, truck) combinations, idle vehicles only.
std::unique_ptr<AssignmentStrategy> makeCyclicStrategy();
/// The pallet type with the most requested pallets first, idle vehicles only.
std::unique_ptr<AssignmentStrategy> makeMaxDemandStrategy();

}  // namespace mission_planner
