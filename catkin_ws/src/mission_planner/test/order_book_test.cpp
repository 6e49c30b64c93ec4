#include <gtest/gtest.h>

#include "mission_planner/order_book.h"

#ifndef MISSION_PLANNER_ORDERS
#define MISSION_PLANNER_ORDERS "orders"
#endif

namespace mission_planner
{
namespace
{
OrderBook s2Book(ReleasePolicy policy)
{
  return OrderBook(makeMissions(readScenario(std::string(MISSION_PLANNER_ORDERS) + "/s2")), policy);
}

std::vector<MissionId> groupOf(const OrderBook& book, const std::string& truck, int group)
{
  return book.plan().groups.at(truck).at(group).missions;
}

bool contains(const std::vector<MissionId>& ids, MissionId id)
{
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

TEST(OrderBookTest, OnGroupDoneReleasesOneGroupAtATime)
{
  OrderBook book = s2Book(ReleasePolicy::OnGroupDone);
  // Truck-1: one group of 6; Truck-2: groups [A] [A C C] [A B] -> 6 + 1 assignable at first.
  EXPECT_EQ(book.assignable().size(), 7u);
  const MissionId first = groupOf(book, "Truck-2", 0)[0];
  const MissionId second = groupOf(book, "Truck-2", 1)[0];
  EXPECT_FALSE(contains(book.assignable(), second));
  EXPECT_THROW(book.assign(second), std::logic_error);
  book.assign(first);
  book.pick(first);
  EXPECT_EQ(book.currentGroup("Truck-2"), 0);
  book.deliver(first);
  EXPECT_EQ(book.currentGroup("Truck-2"), 1);
  EXPECT_TRUE(contains(book.assignable(), second));
}

TEST(OrderBookTest, OnPickupFetchesAGroupOnceTheEarlierArePickedButDeliversInOrder)
{
  OrderBook book = s2Book(ReleasePolicy::OnPickup);
  // Truck-2's groups [A] [A C C] [A B]: a group may be fetched once every pallet before it is on a vehicle.
  EXPECT_EQ(book.assignable().size(), 7u);
  const MissionId first = groupOf(book, "Truck-2", 0)[0];
  const std::vector<MissionId> middle = groupOf(book, "Truck-2", 1);
  const MissionId later = groupOf(book, "Truck-2", 2)[0];
  EXPECT_FALSE(contains(book.assignable(), middle[0]));
  book.assign(first);
  EXPECT_FALSE(contains(book.assignable(), middle[0])) << "assigned is not picked";
  book.pick(first);
  EXPECT_TRUE(contains(book.assignable(), middle[0]));
  EXPECT_FALSE(contains(book.assignable(), later));
  // The trucks' current groups come first in the list.
  const std::vector<MissionId> order = book.assignable();
  const MissionId current = groupOf(book, "Truck-1", 0)[0];
  EXPECT_LT(std::find(order.begin(), order.end(), current), std::find(order.begin(), order.end(), middle[0]));
  for (MissionId id : middle)
  {
    book.assign(id);
    book.pick(id);
  }
  EXPECT_TRUE(contains(book.assignable(), later));
  book.assign(later);
  book.pick(later);
  EXPECT_FALSE(book.mayDeliver(later));
  EXPECT_THROW(book.deliver(later), std::logic_error);
  EXPECT_THROW(book.deliver(middle[0]), std::logic_error);
  book.deliver(first);
  for (MissionId id : middle)
    book.deliver(id);
  EXPECT_TRUE(book.mayDeliver(later));
  book.deliver(later);
}

TEST(OrderBookTest, TransitionsAreChecked)
{
  OrderBook book = s2Book(ReleasePolicy::OnGroupDone);
  const MissionId id = book.assignable().front();
  EXPECT_THROW(book.pick(id), std::logic_error);
  EXPECT_THROW(book.deliver(id), std::logic_error);
  EXPECT_THROW(book.assign(99), std::logic_error);
  book.assign(id);
  EXPECT_THROW(book.assign(id), std::logic_error);
  book.unassign(id);
  EXPECT_EQ(book.state(id), MissionState::Pending);
  book.assign(id);
  book.pick(id);
  book.deliver(id);
  EXPECT_THROW(book.markUndeliverable(id, "late"), std::logic_error);
}

TEST(OrderBookTest, NothingIsLost)
{
  OrderBook book = s2Book(ReleasePolicy::OnGroupDone);
  const MissionId blocked = groupOf(book, "Truck-2", 0)[0];
  book.markUndeliverable(blocked, "Loading-A unreachable");
  EXPECT_EQ(book.reason(blocked), "Loading-A unreachable");
  // An undeliverable pallet does not hold the truck's later groups back.
  EXPECT_EQ(book.currentGroup("Truck-2"), 1);
  while (!book.assignable().empty())
  {
    const MissionId id = book.assignable().front();
    book.assign(id);
    book.pick(id);
    book.deliver(id);
  }
  EXPECT_TRUE(book.complete());
  EXPECT_EQ(book.count(MissionState::Delivered), 11u);
  EXPECT_EQ(book.count(MissionState::Undeliverable), 1u);
}

TEST(OrderBookTest, AStrandedPalletsMissionIsDoneAgain)
{
  OrderBook book = s2Book(ReleasePolicy::OnGroupDone);
  const MissionId id = book.assignable().front();
  EXPECT_THROW(book.strand(id, "nothing picked yet"), std::logic_error);
  book.assign(id);
  EXPECT_THROW(book.strand(id, "nothing picked yet"), std::logic_error);
  book.pick(id);
  book.strand(id, "on agv_2 at node 7");
  EXPECT_EQ(book.state(id), MissionState::Pending);
  ASSERT_EQ(book.stranded().size(), 1u);
  EXPECT_EQ(book.stranded()[0].first, id);
  EXPECT_EQ(book.stranded()[0].second, "on agv_2 at node 7");
  EXPECT_EQ(book.assignable().front(), id);  // to be done again, first of its group
  book.assign(id);
  book.pick(id);
  book.deliver(id);
  EXPECT_EQ(book.stranded().size(), 1u);  // the record stays
}

TEST(OrderBookTest, UnorderedFetchesAndDeliversEverythingAtOnce)
{
  OrderBook book = s2Book(ReleasePolicy::Unordered);
  EXPECT_EQ(book.assignable().size(), 12u);  // all of S2's pallets
  const MissionId last = groupOf(book, "Truck-2", 2)[0];
  EXPECT_TRUE(book.mayDeliver(last));
  book.assign(last);
  book.pick(last);
  book.deliver(last);  // Truck-2's last group first: no loading order
  EXPECT_EQ(book.state(last), MissionState::Delivered);
  EXPECT_EQ(book.assignable().size(), 11u);
}

TEST(OrderBookTest, ParsesPolicyNames)
{
  EXPECT_EQ(parseReleasePolicy("on_group_done"), ReleasePolicy::OnGroupDone);
  EXPECT_EQ(parseReleasePolicy("on_pickup"), ReleasePolicy::OnPickup);
  EXPECT_EQ(parseReleasePolicy("unordered"), ReleasePolicy::Unordered);
  EXPECT_THROW(parseReleasePolicy("eager"), std::invalid_argument);
}

}  // namespace
}  // namespace mission_planner
