// The scheduler's half of the lock-step with the planner: revisions, answers, and the poke after a delivery.
#include <gtest/gtest.h>

#include "task_scheduler/planner_sync.h"

namespace task_scheduler
{
namespace
{
TEST(PlannerSync, EventsAreNumberedAndEachIsARevision)
{
  PlannerSync sync;
  EXPECT_EQ(sync.eventPublished(), 1u);
  sync.changed();
  EXPECT_EQ(sync.eventPublished(), 2u);
  EXPECT_EQ(sync.events(), 2u);
  EXPECT_EQ(sync.revision(), 3u);
  EXPECT_EQ(sync.answered(), 0u);
}

TEST(PlannerSync, AnsweredOnlyWhenBothHalvesHaveCaughtUp)
{
  PlannerSync sync;
  sync.changed();
  sync.changed();
  EXPECT_FALSE(sync.assignmentsAnswered(2));
  EXPECT_EQ(sync.answered(), 0u);
  EXPECT_FALSE(sync.statusAnswered(1));
  EXPECT_EQ(sync.answered(), 1u);
  EXPECT_FALSE(sync.statusAnswered(2));
  EXPECT_EQ(sync.answered(), 2u);
  EXPECT_FALSE(sync.assignmentsAnswered(1));  // a late, older answer changes nothing
  EXPECT_EQ(sync.answered(), 2u);
}

TEST(PlannerSync, ADeliveryPokesOnceThePlannerHasAnsweredIt)
{
  PlannerSync sync;
  sync.eventPublished();  // revision 1: the delivery
  sync.deliveryPublished();
  EXPECT_FALSE(sync.statusAnswered(1));       // half an answer
  EXPECT_TRUE(sync.assignmentsAnswered(1));   // the whole of it: poke now
  sync.changed();                             // revision 2: the assignments taken up
  EXPECT_FALSE(sync.assignmentsAnswered(2));  // no second poke
  EXPECT_FALSE(sync.statusAnswered(2));
}

TEST(PlannerSync, AnUntaggedStatusAlwaysPokes)
{
  PlannerSync sync;
  EXPECT_TRUE(sync.statusAnswered(0));
  EXPECT_TRUE(sync.statusAnswered(0));
  EXPECT_FALSE(sync.assignmentsAnswered(0));
}

}  // namespace
}  // namespace task_scheduler
