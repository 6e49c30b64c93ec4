#pragma once
/// The safety invariants of a fleet state, recounted from the vehicles' positions.
#include <string>
#include <vector>

#include "task_scheduler/fleet_state.h"

namespace task_scheduler
{
/// Every invariant the state breaks, one message each ("node 3 holds vehicles 0 and 2"); empty if none:
/// - no node or cluster holds two vehicles;
/// - no arc holds more vehicles than its capacity;
/// - no two-way arc holds vehicles travelling in opposite directions, no one-way arc a vehicle travelling backwards;
/// - a parking is held by its owner only;
/// - every route ends at its vehicle's parking;
/// - the state's own counts and queues agree with the recount.
/// Resources are counted physically: a vehicle in transition holds its current and its trailing stage.
std::vector<std::string> invariantViolations(const FleetState& state);

}  // namespace task_scheduler
