#pragma once
/// The scheduler's half of the lock-step with the mission planner. The scheduler numbers the states
/// the planner must see (revisions: a pallet event, a mission taken up, a link up or down) and the
/// planner answers each revision with its assignments and its mission status, both tagged with the
/// revision. Two things follow from the answers:
/// - a simulator holds its virtual time until the answered revision has caught up (decisions land on
///   the instant that caused them, as in a batch run);
/// - vehicles freed by a delivery are sent home only once the planner has had its say on them (both
///   halves of the answer), so a new mission is not preceded by a useless trip home.
#include <algorithm>
#include <cstdint>

namespace task_scheduler
{
class PlannerSync
{
public:
  /// Something the planner must see has changed.
  void changed() { ++revision_; }
  /// A pallet event is published: @return its seq (1, 2, ...).
  std::uint64_t eventPublished()
  {
    changed();
    return ++events_;
  }
  /// A delivery freed a vehicle: once the planner has answered it, poke the scheduler.
  void deliveryPublished() { poke_at_ = revision_; }

  /// @return whether to poke now.
  bool assignmentsAnswered(std::uint64_t revision) { return answer(assignments_, revision); }
  /// An untagged status (a planner that does not answer revisions) always pokes, as it always did.
  bool statusAnswered(std::uint64_t revision) { return revision == 0 || answer(status_, revision); }

  std::uint64_t revision() const { return revision_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t answered() const { return std::min(assignments_, status_); }
  /// The revision the mission status has answered so far.
  std::uint64_t statusRevision() const { return status_; }
  /// The revision the assignments have answered so far.
  std::uint64_t assignmentsRevision() const { return assignments_; }

private:
  bool answer(std::uint64_t& half, std::uint64_t revision)
  {
    half = std::max(half, revision);
    if (poke_at_ == 0 || answered() < poke_at_)
      return false;
    poke_at_ = 0;
    return true;
  }

  std::uint64_t revision_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t assignments_ = 0;
  std::uint64_t status_ = 0;
  std::uint64_t poke_at_ = 0;  ///< 0: no poke owed
};

}  // namespace task_scheduler
