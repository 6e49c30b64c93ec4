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
  s.loaded = up && !busy;
  s.ok = ok;
  s.reason = reason;
  return s;
}

TEST(LiftTrackerTest, TheStateAnsweringTheCommandDecides)
{
  LiftTracker tracker(10.0);
  tracker.status(state(4, false, false));
  ASSERT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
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
  ASSERT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
  tracker.status(state(1, false, false, false, "no pallet here"));
  EXPECT_EQ(tracker.poll(0.1), LiftTracker::Outcome::Failed);
  EXPECT_EQ(tracker.reason(), "no pallet here");
}

TEST(LiftTrackerTest, NoAnswerTimesOut)
{
  LiftTracker tracker(2.0);
  ASSERT_EQ(tracker.request(1.0, false), LiftTracker::Take::Send);
  EXPECT_EQ(tracker.poll(2.9), LiftTracker::Outcome::Pending);
  EXPECT_EQ(tracker.poll(3.1), LiftTracker::Outcome::Failed);
  EXPECT_NE(tracker.reason().find("no answer"), std::string::npos);
}

// A goto_bridge started again sends the LIFT under way once more; the first goal was preempted.
TEST(LiftTrackerTest, ARepeatedGoalWhileTravellingAdoptsTheCommandUnderWay)
{
  LiftTracker tracker(10.0);
  tracker.status(state(2, false, false));
  EXPECT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
  tracker.status(state(3, true, true));
  tracker.cancel();  // the goal preempted by the new one
  EXPECT_TRUE(tracker.travelling(1.0));
  EXPECT_EQ(tracker.request(1.0, true), LiftTracker::Take::Adopted);  // no second command to a busy driver
  EXPECT_EQ(tracker.poll(1.1), LiftTracker::Outcome::Pending);
  tracker.status(state(3, true, false));
  EXPECT_EQ(tracker.poll(1.2), LiftTracker::Outcome::Succeeded);
  EXPECT_FALSE(tracker.travelling(1.3));
}

TEST(LiftTrackerTest, ARepeatedGoalBeforeTheDriverAnsweredIsAdoptedToo)
{
  LiftTracker tracker(10.0);
  EXPECT_EQ(tracker.request(0.0, false), LiftTracker::Take::Send);
  tracker.cancel();
  EXPECT_EQ(tracker.request(0.5, false), LiftTracker::Take::Adopted);
  tracker.status(state(1, false, false));
  EXPECT_EQ(tracker.poll(0.6), LiftTracker::Outcome::Succeeded);
}

TEST(LiftTrackerTest, AGoalTheLiftHasAlreadyCarriedOutSucceedsAtOnce)
{
  LiftTracker tracker(10.0);
  EXPECT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
  tracker.cancel();
  tracker.status(state(1, true, false));  // done while nobody listened
  EXPECT_EQ(tracker.request(5.0, true), LiftTracker::Take::Done);
  EXPECT_EQ(tracker.poll(5.1), LiftTracker::Outcome::Idle);  // nothing outstanding
  // Lowered (the pallet handed over): a lower goal again is done too.
  EXPECT_EQ(tracker.request(6.0, false), LiftTracker::Take::Send);
  tracker.status(state(2, false, false));
  EXPECT_EQ(tracker.poll(6.5), LiftTracker::Outcome::Succeeded);
  EXPECT_EQ(tracker.request(7.0, false), LiftTracker::Take::Done);
}

TEST(LiftTrackerTest, UpWithoutAPalletIsNotDone)
{
  LiftTracker tracker(10.0);
  LiftStatus empty = state(0, true, false);
  empty.loaded = false;  // raised, but nothing on it: a pick must still happen
  tracker.status(empty);
  EXPECT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
}

TEST(LiftTrackerTest, AGoalTheOtherWayWhileTravellingIsRefused)
{
  LiftTracker tracker(10.0);
  EXPECT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
  tracker.cancel();
  EXPECT_EQ(tracker.request(0.5, false), LiftTracker::Take::Busy);
  // A driver travelling for a command from before this controller started: its direction is unknown.
  LiftTracker fresh(10.0);
  fresh.status(state(7, true, true));
  EXPECT_EQ(fresh.request(0.0, true), LiftTracker::Take::Busy);
}

TEST(LiftTrackerTest, ACommandNeverAnsweredCountsAsLostAfterTheTimeout)
{
  LiftTracker tracker(2.0);
  tracker.status(state(4, false, false));
  EXPECT_EQ(tracker.request(0.0, true), LiftTracker::Take::Send);
  EXPECT_EQ(tracker.poll(2.5), LiftTracker::Outcome::Failed);
  EXPECT_FALSE(tracker.travelling(2.5));
  EXPECT_EQ(tracker.request(3.0, true), LiftTracker::Take::Send);  // sent again, answered by count 5
  tracker.status(state(5, true, false));
  EXPECT_EQ(tracker.poll(3.5), LiftTracker::Outcome::Succeeded);
}

}  // namespace
}  // namespace agv_controller
