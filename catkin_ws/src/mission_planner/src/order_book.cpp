#include "mission_planner/order_book.h"

#include <algorithm>
#include <stdexcept>

namespace mission_planner
{
namespace
{
const char* stateName(MissionState state)
{
  switch (state)
  {
    case MissionState::Pending:
      return "pending";
    case MissionState::Assigned:
      return "assigned";
    case MissionState::Picked:
      return "picked";
    case MissionState::Delivered:
      return "delivered";
    case MissionState::Undeliverable:
      break;
  }
  return "undeliverable";
}

}  // namespace

ReleasePolicy parseReleasePolicy(const std::string& name)
{
  if (name == "on_group_done")
    return ReleasePolicy::OnGroupDone;
  if (name == "on_pickup")
    return ReleasePolicy::OnPickup;
  if (name == "unordered")
    return ReleasePolicy::Unordered;
  throw std::invalid_argument("release: unknown release policy '" + name + "' (on_group_done, on_pickup, unordered)");
}

OrderBook::OrderBook(MissionPlan plan, ReleasePolicy policy)
  : plan_(std::move(plan)),
    policy_(policy),
    state_(plan_.missions.size(), MissionState::Pending),
    reason_(plan_.missions.size())
{
}

std::vector<MissionId> OrderBook::add(const TruckOrder& order)
{
  const std::vector<MissionId> added = appendMissions(plan_, order);
  state_.resize(plan_.missions.size(), MissionState::Pending);
  reason_.resize(plan_.missions.size());
  return added;
}

bool OrderBook::finished(MissionId id) const
{
  return state_[id] == MissionState::Delivered || state_[id] == MissionState::Undeliverable;
}

int OrderBook::currentGroup(const std::string& truck) const
{
  const std::vector<LoadingGroup>& groups = plan_.groups.at(truck);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (MissionId id : groups[g].missions)
      if (!finished(id))
        return static_cast<int>(g);
  return static_cast<int>(groups.size());
}

bool OrderBook::earlierPicked(const Mission& mission) const
{
  const std::vector<LoadingGroup>& groups = plan_.groups.at(mission.truck);
  for (int g = 0; g < mission.group; ++g)
    for (MissionId id : groups[static_cast<std::size_t>(g)].missions)
      if (state_[id] == MissionState::Pending || state_[id] == MissionState::Assigned)
        return false;
  return true;
}

bool OrderBook::mayDeliver(MissionId id) const
{
  const Mission& mission = plan_.missions.at(id);
  return policy_ == ReleasePolicy::Unordered || mission.group == currentGroup(mission.truck);
}

std::vector<MissionId> OrderBook::assignable() const
{
  std::vector<MissionId> now, later;
  for (const Mission& mission : plan_.missions)
  {
    if (state_[mission.id] != MissionState::Pending)
      continue;
    if (mayDeliver(mission.id))
      now.push_back(mission.id);
    else if (policy_ == ReleasePolicy::OnPickup && earlierPicked(mission))
      later.push_back(mission.id);
  }
  now.insert(now.end(), later.begin(), later.end());
  return now;
}

void OrderBook::expect(MissionId id, MissionState expected, const char* action) const
{
  if (id < 0 || static_cast<std::size_t>(id) >= state_.size())
    throw std::logic_error(std::string(action) + ": no mission " + std::to_string(id));
  if (state_[id] != expected)
    throw std::logic_error(std::string(action) + ": mission " + std::to_string(id) + " is " + stateName(state_[id]) +
                           ", not " + stateName(expected));
}

void OrderBook::assign(MissionId id)
{
  expect(id, MissionState::Pending, "assign");
  if (policy_ == ReleasePolicy::OnGroupDone && !mayDeliver(id))
    throw std::logic_error("assign: mission " + std::to_string(id) + " belongs to a loading group not yet released");
  state_[id] = MissionState::Assigned;
}

void OrderBook::unassign(MissionId id)
{
  expect(id, MissionState::Assigned, "unassign");
  state_[id] = MissionState::Pending;
}

void OrderBook::strand(MissionId id, const std::string& reason)
{
  expect(id, MissionState::Picked, "strand");
  state_[id] = MissionState::Pending;
  stranded_.emplace_back(id, reason);
}

void OrderBook::pick(MissionId id)
{
  expect(id, MissionState::Assigned, "pick");
  state_[id] = MissionState::Picked;
}

void OrderBook::deliver(MissionId id)
{
  expect(id, MissionState::Picked, "deliver");
  if (!mayDeliver(id))
    throw std::logic_error("deliver: mission " + std::to_string(id) + " would break " + plan_.missions[id].truck +
                           "'s loading order (its group is not the current one)");
  state_[id] = MissionState::Delivered;
}

void OrderBook::markUndeliverable(MissionId id, const std::string& reason)
{
  if (id < 0 || static_cast<std::size_t>(id) >= state_.size())
    throw std::logic_error("undeliverable: no mission " + std::to_string(id));
  if (finished(id))
    throw std::logic_error("undeliverable: mission " + std::to_string(id) + " is already " + stateName(state_[id]));
  state_[id] = MissionState::Undeliverable;
  reason_[id] = reason;
}

std::size_t OrderBook::count(MissionState state) const
{
  return static_cast<std::size_t>(std::count(state_.begin(), state_.end(), state));
}

bool OrderBook::complete() const
{
  return count(MissionState::Delivered) + count(MissionState::Undeliverable) == state_.size();
}

}  // namespace mission_planner
