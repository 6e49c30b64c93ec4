#pragma once
/// The Banker's algorithm as a safety test (paper Section VI).
#include "task_scheduler/safety_test.h"
#include "task_scheduler/sequential_completion.h"

namespace task_scheduler
{
/// Safe if the vehicles can finish their remaining routes one by one, each alone with the others static
/// (SequentialCompletion).
class BankerSafety : public SafetyTest
{
public:
  std::string name() const override { return "banker"; }
  bool isSafe(FleetState& state, VehicleIndex mover) override;
  void findFinishable(FleetState& state, std::vector<char>& finishable) override;
  /// The vehicles the last refused state could not finish.
  const std::vector<VehicleIndex>* obstacles() const override { return known_ ? &obstacles_ : nullptr; }

private:
  SequentialCompletion completion_;
  std::vector<VehicleIndex> obstacles_;
  bool known_ = false;
};

}  // namespace task_scheduler
