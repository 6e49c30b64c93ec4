#pragma once
/// The Banker's test on a conjunctive RAS: which vehicles can finish their routes one at a time.
#include <cstdint>
#include <vector>

#include "task_scheduler/fleet_state.h"

namespace task_scheduler
{
/// Repeatedly finishes a candidate vehicle (FleetState::candidate) that can run its whole remaining route alone
/// while every other unfinished vehicle stays where it is (holders' view): every resource ahead of it is held by
/// no other unfinished vehicle, and it is first on its arc. A finished vehicle goes to its parking, which no other
/// route uses, so it releases what it held. Finishing only frees resources, so the order does not matter and the
/// set found is the largest one.
///
/// Incremental: one pass over the remaining stages counts, per vehicle, the stages blocked by others; finishing a
/// vehicle updates only the counts of vehicles waiting on its resource. O(total remaining stages) per run, no
/// allocation once warmed up.
class SequentialCompletion
{
public:
  /// Runs the test on the state (not changed). If finished is given, it is resized to vehicleCount() and marks
  /// the candidates finished. A vehicle given as absent is left out altogether, as if it were not there.
  /// @return how many candidates cannot finish (0: the state is Banker-safe)
  std::size_t run(const FleetState& state, std::vector<char>* finished = nullptr, VehicleIndex absent = kNoVehicle);
  /// The candidates the last run() could not finish, on the same state. They block one another (or are blocked by
  /// static vehicles), so they stay unfinished whatever the other vehicles do, as long as none of them moves.
  void unfinished(const FleetState& state, std::vector<VehicleIndex>& out) const;

private:
  std::vector<std::uint32_t> blocked_stages_;       ///< per vehicle
  std::vector<char> removed_;                       ///< per vehicle
  std::vector<std::uint32_t> queue_position_;       ///< per vehicle on an arc: index in the arc's holder queue
  std::vector<std::int32_t> slot_;                  ///< per resource: index into the per-held-resource arrays, or -1
  std::vector<ResourceId> slot_resource_;           ///< per slot
  std::vector<std::uint32_t> live_holders_;         ///< per slot: unfinished vehicles on it
  std::vector<std::uint32_t> front_;                ///< per slot: holder queue index of the first unfinished vehicle
  std::vector<std::vector<VehicleIndex>> waiters_;  ///< per slot: one entry per blocked stage ahead of a vehicle
  std::vector<VehicleIndex> ready_;
  VehicleIndex absent_ = kNoVehicle;
};

}  // namespace task_scheduler
