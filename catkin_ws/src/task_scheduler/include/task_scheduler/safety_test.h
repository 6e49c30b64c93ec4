#pragma once
/// The supervisor's safety tests behind one small interface (nav_core style), chosen by name.
#include <memory>
#include <string>
#include <vector>

#include "task_scheduler/fleet_state.h"

namespace task_scheduler
{
/// Decides whether a state is safe: every candidate vehicle (online, not blocked, route unfinished) can be shown
/// to finish, with offline and blocked vehicles static. A safe state has at least one continuation in which all
/// candidates finish, so a supervisor that only enters safe states never deadlocks. Both tests are sufficient
/// conditions (exact safety is NP-complete); they differ in how many safe states they recognise.
class SafetyTest
{
public:
  virtual ~SafetyTest() = default;
  /// The parameter value that selects it (SchedulerParams::supervisor).
  virtual std::string name() const = 0;
  /// Whether the state is safe. mover is the vehicle whose move or new route produced it. May try moves on the
  /// state but leaves it as it found it.
  virtual bool isSafe(FleetState& state, VehicleIndex mover) = 0;
  /// Marks (resizing finishable to vehicleCount()) a set of candidates that can all finish, as large as the test
  /// can find; used to tell which vehicles an offline vehicle blocks. Leaves the state as it found it.
  virtual void findFinishable(FleetState& state, std::vector<char>& finishable) = 0;
  /// After isSafe() answered false: vehicles such that the answer stays false as long as none of them moves and no
  /// route, online or blocked flag changes; nullptr if the test cannot tell. Valid until the next call. Lets the
  /// supervisor skip re-checking waiting vehicles that nothing relevant has happened to.
  virtual const std::vector<VehicleIndex>* obstacles() const { return nullptr; }
};

/// "banker", "modified_banker" or "lookahead".
/// @throws std::invalid_argument naming the test if unknown
std::unique_ptr<SafetyTest> makeSafetyTest(const std::string& name);

}  // namespace task_scheduler
