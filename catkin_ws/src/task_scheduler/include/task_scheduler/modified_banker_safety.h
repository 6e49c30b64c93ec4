#pragma once
/// The paper's modified Banker's algorithm (Section VI): less conservative for some layouts.
#include "task_scheduler/safety_test.h"
#include "task_scheduler/sequential_completion.h"

namespace task_scheduler
{
/// Safe if Banker-safe, or if the mover alone, advancing stage by stage along its route with every other vehicle
/// static (each step feasible: room, no oncoming vehicle, first on its arc), reaches a Banker-safe state. Such a
/// state is safe: the mover's advance followed by the Banker's order finishes everyone.
///
/// The cost over the Banker's test is one sequential completion per stage advanced, paid only when the Banker's
/// test alone refuses.
class ModifiedBankerSafety : public SafetyTest
{
public:
  std::string name() const override { return "modified_banker"; }
  bool isSafe(FleetState& state, VehicleIndex mover) override;
  /// The Banker's set, or larger sets found by letting one vehicle outside it advance first (taken only if that
  /// vehicle finishes too, since everyone outside the set is held static where it is).
  void findFinishable(FleetState& state, std::vector<char>& finishable) override;

private:
  SequentialCompletion completion_;
  std::vector<char> trial_;
};

}  // namespace task_scheduler
