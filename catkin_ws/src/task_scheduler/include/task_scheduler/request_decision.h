#pragma once
/// The supervisor's rule for one request, shared by the Supervisor and the exhaustive verification.
#include "task_scheduler/fleet_state.h"
#include "task_scheduler/safety_test.h"
#include "task_scheduler/verdict.h"

namespace task_scheduler
{
/// Whether vehicle v may enter its next stage now: physically possible (FleetState::physicalCheck), the vehicle
/// not blocked, and the state after the move safe by test. With test == nullptr only the physical check is made:
/// the "no supervisor" baseline, which is collision-free but not deadlock-free. Leaves the state as it found it;
/// on Granted the caller commits with state.enterNext(v).
Verdict decideRequest(FleetState& state, SafetyTest* test, VehicleIndex v);
/// The safety half of it: Granted if the state after v's move is safe by test, else Unsafe.
Verdict safetyVerdict(FleetState& state, SafetyTest& test, VehicleIndex v);

}  // namespace task_scheduler
