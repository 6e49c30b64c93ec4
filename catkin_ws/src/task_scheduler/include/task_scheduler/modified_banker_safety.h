#pragma once
/// The paper's modified Banker's algorithm (Section VI): less conservative for some layouts.
#include <cstdint>
#include <vector>

#include "task_scheduler/safety_test.h"
#include "task_scheduler/sequential_completion.h"

namespace task_scheduler
{
/// Safe if Banker-safe, or if the mover alone, advancing stage by stage along its route with every other vehicle
/// static (each step feasible: room, no oncoming vehicle, first on its arc), reaches a Banker-safe state. Such a
/// state is safe: the mover's advance followed by the Banker's order finishes everyone.
///
/// When the Banker's test refuses, two cheap checks decide most cases exactly: if the others cannot finish even
/// without the mover, nothing helps; if the mover can advance to a stage no other route still needs (and past any
/// static vehicle), the others finish as if it were not there and it finishes last. Only otherwise is the Banker's
/// test rerun at every stage of the advance.
class ModifiedBankerSafety : public SafetyTest
{
public:
  std::string name() const override { return "modified_banker"; }
  bool isSafe(FleetState& state, VehicleIndex mover) override;
  /// The Banker's set, or larger sets found by letting one vehicle outside it advance first (taken only if that
  /// vehicle finishes too, since everyone outside the set is held static where it is).
  void findFinishable(FleetState& state, std::vector<char>& finishable) override;
  /// Known when the others could not finish even without the mover: those that could not.
  const std::vector<VehicleIndex>* obstacles() const override { return known_ ? &obstacles_ : nullptr; }

private:
  void addAdvanceBlockers(const FleetState& state, VehicleIndex mover);

  SequentialCompletion completion_;
  std::vector<char> trial_;
  std::vector<VehicleIndex> obstacles_;
  bool known_ = false;
  std::vector<std::uint32_t> needed_;       ///< per resource: stamp_ if another candidate's route still needs it
  std::vector<std::uint32_t> static_held_;  ///< per resource: stamp_ if a static vehicle holds it
  std::vector<std::size_t> last_use_;       ///< per resource: last stage of the mover's route on it
  std::vector<std::uint32_t> last_use_stamp_;
  std::vector<std::size_t> worst_;           ///< per resource: furthest mover stage held by a vehicle needing it
  std::vector<VehicleIndex> worst_vehicle_;  ///< that vehicle
  std::vector<VehicleIndex> residual_;
  std::vector<std::uint32_t> worst_stamp_;
  std::uint32_t stamp_ = 0;
};

}  // namespace task_scheduler
