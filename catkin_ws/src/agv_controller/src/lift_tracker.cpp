#include "agv_controller/lift_tracker.h"

namespace agv_controller
{
void LiftTracker::status(const LiftStatus& status)
{
  known_count_ = status.command_count;
  known_ = true;
  last_ = status;
  if (outcome_ != Outcome::Pending || status.command_count < expected_)
    return;
  if (!status.ok)
  {
    outcome_ = Outcome::Failed;
    reason_ = status.reason.empty() ? "lift: refused by the driver" : status.reason;
  }
  else if (!status.busy)
  {
    outcome_ = status.up == up_ ? Outcome::Succeeded : Outcome::Failed;
    reason_ = outcome_ == Outcome::Succeeded ? "" : std::string("lift: stopped ") + (status.up ? "up" : "down");
  }
}

LiftTracker::Take LiftTracker::request(double time, bool up)
{
  if (travelling(time))
  {
    if (!sent_ || up != up_)
      return Take::Busy;
    outcome_ = Outcome::Pending;  // the command's start time keeps bounding the wait
    reason_.clear();
    return Take::Adopted;
  }
  if (known_ && last_.up == up && last_.loaded == up)
    return Take::Done;
  start(time, up);
  return Take::Send;
}

bool LiftTracker::travelling(double time) const
{
  // Our command not yet answered (within the timeout: after it, the command counts as lost), or answered
  // while the lift still moves.
  return (sent_ && known_count_ < expected_ && time - started_ <= timeout_s_) || (known_ && last_.busy);
}

void LiftTracker::start(double time, bool up)
{
  sent_ = true;
  expected_ = known_count_ + 1;
  up_ = up;
  started_ = time;
  outcome_ = Outcome::Pending;
  reason_.clear();
}

LiftTracker::Outcome LiftTracker::poll(double time)
{
  if (outcome_ == Outcome::Pending && time - started_ > timeout_s_)
  {
    outcome_ = Outcome::Failed;
    reason_ = "lift: no answer from the driver within " + std::to_string(timeout_s_) + " s";
  }
  const Outcome outcome = outcome_;
  if (outcome == Outcome::Succeeded || outcome == Outcome::Failed)
    outcome_ = Outcome::Idle;
  return outcome;
}

}  // namespace agv_controller
