#include <gtest/gtest.h>

#include "warehousim/lock_step.h"

namespace warehousim
{
namespace
{
/// States whose mission status answers what the states say was answered.
StatesView states(std::uint64_t revision, std::uint64_t answered, std::vector<StateView> vehicles)
{
  return StatesView{revision, answered, answered, std::move(vehicles)};
}

TEST(LockStepTest, CaughtUpWhenEveryReportIsCountedAndAnswered)
{
  const std::vector<LinkView> links = {{"agv_1", 3, 0, true}, {"agv_2", 0, 0, true}};
  EXPECT_TRUE(statesCaughtUp(states(5, 5, {{"agv_2", 0, 0, true}, {"agv_1", 3, 0, true}}), links));
  EXPECT_FALSE(statesCaughtUp(states(5, 4, {{"agv_1", 3, 0, true}, {"agv_2", 0, 0, true}}), links)) << "not answered";
  EXPECT_FALSE(statesCaughtUp(states(5, 5, {{"agv_1", 2, 0, true}, {"agv_2", 0, 0, true}}), links))
    << "a report not in";
  EXPECT_FALSE(statesCaughtUp(states(5, 5, {{"agv_1", 3, 0, true}}), links)) << "a vehicle missing";
  EXPECT_FALSE(statesCaughtUp(states(0, 0, {{"agv_1", 3, 0, true}, {"agv_2", 0, 0, true}}), links)) << "unnumbered";
}

TEST(LockStepTest, StatesAheadOfTheCommandsAreNotCaughtUp)
{
  // The scheduler puts its commands on TCP before the states on ROS, but nothing orders the two
  // transports for the receiver: the states say how many commands they follow.
  const StatesView five = states(5, 5, {{"agv_1", 3, 7, true}});
  EXPECT_FALSE(statesCaughtUp(five, {{"agv_1", 3, 6, true}})) << "command 7 is still on its way";
  EXPECT_TRUE(statesCaughtUp(five, {{"agv_1", 3, 7, true}}));
  EXPECT_FALSE(statesCaughtUp(five, {{"agv_1", 3, 8, true}})) << "the states predate command 8";
}

TEST(LockStepTest, StatesFromBeforeAConnectionAreNotCaughtUp)
{
  // The start of a run: agv_2's link came up after the scheduler published (and the planner
  // answered) states that show it offline. Going on then would run the first 10 s without the
  // planner's dispatch to the whole fleet (issue 13, finding 7: time_s 10 s late, idle 10 s longer).
  const std::vector<LinkView> links = {{"agv_1", 0, 0, true}, {"agv_2", 0, 0, true}};
  EXPECT_FALSE(statesCaughtUp(states(1, 1, {{"agv_1", 0, 0, true}, {"agv_2", 0, 0, false}}), links));
  EXPECT_TRUE(statesCaughtUp(states(2, 2, {{"agv_1", 0, 0, true}, {"agv_2", 0, 0, true}}), links));
  // A link that is down is not the states' business (the fleet waits for its links anyway).
  EXPECT_TRUE(statesCaughtUp(states(1, 1, {{"agv_1", 0, 0, true}, {"agv_2", 0, 0, false}}),
                             {{"agv_1", 0, 0, true}, {"agv_2", 0, 0, false}}));
}

TEST(LockStepTest, ABreakdownIsCaughtUpOnceRetiredAndTheStatusAnswered)
{
  // agv_1 reported a FAULT: time goes on once the scheduler shows it retired and the planner's mission status
  // (which names the missions it reports undeliverable) answers the same revision.
  const std::vector<LinkView> links = {{"agv_1", 3, 0, true, true}};
  EXPECT_FALSE(statesCaughtUp(states(5, 5, {{"agv_1", 3, 0, true, false}}), links)) << "not retired yet";
  EXPECT_TRUE(statesCaughtUp(states(6, 6, {{"agv_1", 3, 0, true, true}}), links));
  StatesView status_late = states(6, 6, {{"agv_1", 3, 0, true, true}});
  status_late.status_answers = 5;
  EXPECT_FALSE(statesCaughtUp(status_late, links)) << "the mission status is still on its way";
}

TEST(LockStepTest, ALinkThatIsDownIsCaughtUpOnceShownOffline)
{
  // agv_1's bridge died: time goes on once the scheduler shows it offline; what its old session counted is over.
  const std::vector<LinkView> links = {{"agv_1", 3, 0, false, false, true}};
  EXPECT_FALSE(statesCaughtUp(states(5, 5, {{"agv_1", 3, 7, true}}), links)) << "still shown online";
  EXPECT_TRUE(statesCaughtUp(states(6, 6, {{"agv_1", 3, 7, false}}), links));
  EXPECT_FALSE(statesCaughtUp(states(6, 6, {{"agv_1", 2, 7, false}}), links)) << "a report not in";
  EXPECT_TRUE(statesCaughtUp(states(7, 7, {{"agv_1", 3, 7, true, true}}), links)) << "retired for its silence";
}

}  // namespace
}  // namespace warehousim
