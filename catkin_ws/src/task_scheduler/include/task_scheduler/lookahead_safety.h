#pragma once
/// A less conservative safety test: a bounded search over interleaved moves of all vehicles.
#include <cstddef>
#include <string>
#include <unordered_set>
#include <vector>

#include "task_scheduler/modified_banker_safety.h"
#include "task_scheduler/safety_test.h"
#include "task_scheduler/sequential_completion.h"

namespace task_scheduler
{
/// Safe if the modified Banker's test says so, or if a depth-first search over single-stage moves of any vehicles
/// (each feasible with every other vehicle where it is: room, no oncoming vehicle, first on its arc) reaches a
/// Banker-safe state. Such a state is safe: the moves found followed by the Banker's order finish everyone.
///
/// The Banker's test lets vehicles finish one whole route at a time, so two vehicles that can only pass each other
/// by one waiting in a side lane of its own route (a station spur, a loop) are refused; the search finds such
/// orders. It gives up after max_expansions states and then answers unsafe, so it is never wrong, only sometimes
/// as conservative as the modified Banker's test.
class LookaheadSafety : public SafetyTest
{
public:
  explicit LookaheadSafety(std::size_t max_expansions = 4000) : max_expansions_(max_expansions) {}
  std::string name() const override { return "lookahead"; }
  bool isSafe(FleetState& state, VehicleIndex mover) override;
  /// As the modified Banker's test (offline handling stays as proven there).
  void findFinishable(FleetState& state, std::vector<char>& finishable) override;

private:
  bool search(FleetState& state, VehicleIndex first);

  ModifiedBankerSafety modified_;
  SequentialCompletion completion_;
  std::unordered_set<std::string> seen_;
  std::size_t max_expansions_;
  std::size_t expansions_ = 0;
};

}  // namespace task_scheduler
