#include "warehousim/monitor.h"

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

Monitor::Monitor(const mission_planner::MissionPlan& orders, double deadlock_timeout_s, bool in_order)
  : loading_(orders, in_order), deadlock_timeout_s_(deadlock_timeout_s), stall_(deadlock_timeout_s)
{
}

void Monitor::reported(mission_planner::MissionId mission)
{
  loading_.giveUp(mission);
}

void Monitor::checkDelivery(const warehouse_model::Delivery& delivery)
{
  if (!pallets_seen_.insert(delivery.pallet).second)
  {
    ++lost_or_duplicated_;
    report_.push_back(at(delivery.time) + "pallet " + std::to_string(delivery.pallet) + " delivered twice");
  }
  const warehouse_model::LoadingOrder::Verdict verdict = loading_.deliver(delivery.truck, delivery.pallet_type);
  if (verdict != warehouse_model::LoadingOrder::Verdict::Taken)
  {
    ++order_violations_;
    report_.push_back(at(delivery.time) +
                      warehouse_model::describe(verdict, delivery.truck, delivery.pallet_type, delivery.vehicle));
  }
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
        where << std::fixed << std::setprecision(2) << "(" << f.pose.x << ", " << f.pose.y << ")";
        report_.push_back(at(world.now()) + "collision between " + world.vehicleName(a) + " and " +
                          world.vehicleName(b) + " at " + where.str());
      }
      else if (!touching)
        touching_.erase({a, b});
    }
  for (; deliveries_seen_ < world.deliveries().size(); ++deliveries_seen_)
    checkDelivery(world.deliveries()[deliveries_seen_]);

  if (stall_.check(world.now(), missions_left, world.lastActivity()))
  {
    ++deadlocks_;
    report_.push_back(at(world.now()) + "deadlock: missions left and no vehicle has moved for " +
                      std::to_string(static_cast<int>(deadlock_timeout_s_)) + " s");
  }
}

void Monitor::finish(const SimWorld& world)
{
  for (const warehouse_model::LoadingOrder::Missing& missing : loading_.missing())
  {
    lost_or_duplicated_ += missing.count;
    report_.push_back(at(world.now()) + missing.truck + " is still missing " + std::to_string(missing.count) + " x " +
                      missing.pallet_type);
  }
}

}  // namespace warehousim
