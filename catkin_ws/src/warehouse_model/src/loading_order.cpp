#include "warehouse_model/loading_order.h"

#include <map_processing/fleet.h>

#include <algorithm>

namespace warehouse_model
{
LoadingOrder::LoadingOrder(const mission_planner::MissionPlan& orders, bool in_order) : in_order_(in_order)
{
  extend(orders);
}

void LoadingOrder::extend(const mission_planner::MissionPlan& orders)
{
  for (const mission_planner::Mission& mission : orders.missions)
    type_of_.emplace(mission.id, mission.pallet_type);
  for (const auto& [truck, groups] : orders.groups)
    for (std::size_t g = expected_[truck].size(); g < groups.size(); ++g)
    {
      std::map<std::string, int> counts;
      for (mission_planner::MissionId id : groups[g].missions)
      {
        const auto type = type_of_.find(id);
        if (type == type_of_.end())
          continue;  // a group naming a mission the plan does not hold expects nothing for it
        ++counts[type->second];
        group_of_[id] = {truck, expected_[truck].size()};
      }
      expected_[truck].push_back(counts);
    }
}

LoadingOrder::Verdict LoadingOrder::deliver(const std::string& truck, const std::string& pallet_type)
{
  auto expected = expected_.find(truck);
  if (expected == expected_.end())
    return Verdict::NotOrdered;
  std::vector<std::map<std::string, int>>& groups = expected->second;
  // In order: the first group not yet loaded; in any order, the first that still expects this type.
  auto open = std::find_if(groups.begin(), groups.end(),
                           [&](const std::map<std::string, int>& g)
                           { return in_order_ ? !g.empty() : g.count(pallet_type) > 0; });
  if (open == groups.end() || !open->count(pallet_type))
    return in_order_ ? Verdict::OutOfOrder : Verdict::NotOrdered;
  if (--(*open)[pallet_type] == 0)
    open->erase(pallet_type);
  return Verdict::Taken;
}

void LoadingOrder::giveUp(mission_planner::MissionId mission)
{
  const auto group = group_of_.find(mission);
  if (group == group_of_.end())
    return;
  const auto& [truck, index] = group->second;
  std::map<std::string, int>& counts = expected_[truck][index];
  const std::string& type = type_of_.at(mission);
  if (counts.count(type) > 0 && --counts[type] == 0)
    counts.erase(type);
  group_of_.erase(group);  // given up once
}

std::vector<LoadingOrder::Missing> LoadingOrder::missing() const
{
  std::vector<Missing> out;
  for (const auto& [truck, groups] : expected_)
    for (const auto& group : groups)
      for (const auto& [type, count] : group)
        out.push_back({truck, type, count});
  return out;
}

std::string describe(LoadingOrder::Verdict verdict, const std::string& truck, const std::string& pallet_type,
                     std::size_t vehicle)
{
  switch (verdict)
  {
    case LoadingOrder::Verdict::NotOrdered:
      return truck + " ordered nothing but got a " + pallet_type;
    case LoadingOrder::Verdict::OutOfOrder:
      return truck + " got a " + pallet_type + " from " + map_processing::vehicleName(vehicle) +
             " out of its loading order";
    case LoadingOrder::Verdict::Taken:
      break;
  }
  return "";
}

}  // namespace warehouse_model
