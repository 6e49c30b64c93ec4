#include "warehousim/monitor.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace warehousim
{
namespace
{
std::string at(double time)
{
  std::ostringstream out;
  out << "t=" << std::fixed << std::setprecision(2) << time << "s: ";
  return out.str();
}

}  // namespace

Monitor::Monitor(const mission_planner::MissionPlan& orders, double deadlock_timeout_s)
  : deadlock_timeout_s_(deadlock_timeout_s)
{
  for (const auto& [truck, groups] : orders.groups)
    for (const mission_planner::LoadingGroup& group : groups)
    {
      std::map<std::string, int> counts;
      for (mission_planner::MissionId id : group.missions)
      {
        ++counts[orders.missions[id].pallet_type];
        group_of_[id] = {truck, expected_[truck].size()};
        type_of_[id] = orders.missions[id].pallet_type;
      }
      expected_[truck].push_back(counts);
    }
}

void Monitor::reported(mission_planner::MissionId mission)
{
  if (!reported_.insert(mission).second || group_of_.count(mission) == 0)
    return;
  const auto& [truck, group] = group_of_.at(mission);
  std::map<std::string, int>& counts = expected_[truck][group];
  const std::string& type = type_of_.at(mission);
  if (counts.count(type) > 0 && --counts[type] == 0)
    counts.erase(type);
}

void Monitor::checkDelivery(const Delivery& delivery)
{
  if (!pallets_seen_.insert(delivery.pallet).second)
  {
    ++lost_or_duplicated_;
    report_.push_back(at(delivery.time) + "pallet " + std::to_string(delivery.pallet) + " delivered twice");
  }
  auto truck = expected_.find(delivery.truck);
  if (truck == expected_.end())
  {
    ++order_violations_;
    report_.push_back(at(delivery.time) + delivery.truck + " ordered nothing but got a " + delivery.pallet_type);
    return;
  }
  std::vector<std::map<std::string, int>>& groups = truck->second;
  auto open =
    std::find_if(groups.begin(), groups.end(), [](const std::map<std::string, int>& g) { return !g.empty(); });
  if (open == groups.end() || !open->count(delivery.pallet_type))
  {
    ++order_violations_;
    report_.push_back(at(delivery.time) + delivery.truck + " got a " + delivery.pallet_type + " from agv_" +
                      std::to_string(delivery.vehicle + 1) + " out of its loading order");
    return;
  }
  if (--(*open)[delivery.pallet_type] == 0)
    open->erase(delivery.pallet_type);
}

void Monitor::check(const SimWorld& world, bool missions_left)
{
  for (std::size_t a = 0; a < world.vehicleCount(); ++a)
    for (std::size_t b = a + 1; b < world.vehicleCount(); ++b)
    {
      const bool touching = overlap(world.footprint(a), world.footprint(b));
      if (touching && touching_.insert({a, b}).second)
      {
        ++collisions_;
        const Footprint f = world.footprint(a);
        std::ostringstream where;
        where << std::fixed << std::setprecision(2) << "(" << f.pose.position.x << ", " << f.pose.position.y << ")";
        report_.push_back(at(world.now()) + "collision between " + world.vehicleName(a) + " and " +
                          world.vehicleName(b) + " at " + where.str());
      }
      else if (!touching)
        touching_.erase({a, b});
    }
  for (; deliveries_seen_ < world.deliveries().size(); ++deliveries_seen_)
    checkDelivery(world.deliveries()[deliveries_seen_]);

  const bool stuck = missions_left && world.now() - world.lastActivity() > deadlock_timeout_s_;
  if (stuck && !in_deadlock_)
  {
    ++deadlocks_;
    report_.push_back(at(world.now()) + "deadlock: missions left and no vehicle has moved for " +
                      std::to_string(static_cast<int>(deadlock_timeout_s_)) + " s");
  }
  in_deadlock_ = stuck;
}

void Monitor::finish(const SimWorld& world)
{
  for (const auto& [truck, groups] : expected_)
    for (const auto& group : groups)
      for (const auto& [type, count] : group)
      {
        lost_or_duplicated_ += count;
        report_.push_back(at(world.now()) + truck + " is still missing " + std::to_string(count) + " x " + type);
      }
}

}  // namespace warehousim
