#include <gtest/gtest.h>

#include "agv_controller/lift_tracker.h"

namespace agv_controller
{
namespace
{
LiftStatus state(std::uint32_t count, bool up, bool busy, bool ok = true, const std::string& reason = "")
{
  LiftStatus s;
  s.command_count = count;
  s.up = up;
  s.busy = busy;
  s.ok = ok;
  s.reason = reason;
  return s;
}

TEST(LiftTrackerTest, TheStateAnsweringTheCommandDecides)
{
  LiftTracker tracker(10.0);
  tracker.status(state(4, false, false));
  tracker.start(0.0, true);
  EXPECT_EQ(tracker.poll(0.1), LiftTracker::Outcome::Pending);
  tracker.status(state(4, false, false));  // an older answer: not ours
  EXPECT_EQ(tracker.poll(0.2), LiftTracker::Outcome::Pending);
  tracker.status(state(5, true, true));  // ours, travelling
  EXPECT_EQ(tracker.poll(0.3), LiftTracker::Outcome::Pending);
  tracker.status(state(5, true, false));
  EXPECT_EQ(tracker.poll(0.4), LiftTracker::Outcome::Succeeded);
  EXPECT_EQ(tracker.poll(0.5), LiftTracker::Outcome::Idle);
}

TEST(LiftTrackerTest, ARefusalFailsWithItsReason)
{
  LiftTracker tracker(10.0);
  tracker.start(0.0, true);
  tracker.status(state(1, false, false, false, "no pallet here"));
  EXPECT_EQ(tracker.poll(0.1), LiftTracker::Outcome::Failed);
  EXPECT_EQ(tracker.reason(), "no pallet here");
}

TEST(LiftTrackerTest, NoAnswerTimesOut)
{
  LiftTracker tracker(2.0);
  tracker.start(1.0, false);
  EXPECT_EQ(tracker.poll(2.9), LiftTracker::Outcome::Pending);
  EXPECT_EQ(tracker.poll(3.1), LiftTracker::Outcome::Failed);
  EXPECT_NE(tracker.reason().find("no answer"), std::string::npos);
}

}  // namespace
}  // namespace agv_controller
