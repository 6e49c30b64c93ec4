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
  // Every pair that touches, found by sweeping along x (only footprints within reach of each other can touch):
  // all pairs of hundreds of vehicles at every step were most of a large run's time.
  const std::size_t n = world.vehicleCount();
  std::vector<Footprint> footprints(n);
  std::vector<std::size_t> by_x(n);
  double widest = 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    footprints[v] = world.footprint(v);
    by_x[v] = v;
    widest = std::max(widest, reach(footprints[v]));
  }
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return footprints[a].pose.x < footprints[b].pose.x; });
  std::vector<std::pair<std::size_t, std::size_t>> touching;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n && footprints[by_x[j]].pose.x - footprints[by_x[i]].pose.x < 2.0 * widest; ++j)
      if (overlap(footprints[by_x[i]], footprints[by_x[j]]))
        touching.push_back(std::minmax(by_x[i], by_x[j]));
  std::sort(touching.begin(), touching.end());  // the reports in the order of the vehicles' names
  for (const auto& [a, b] : touching)
    if (!std::binary_search(touching_.begin(), touching_.end(), std::make_pair(a, b)))
    {
      ++collisions_;
      std::ostringstream where;
      where << std::fixed << std::setprecision(2) << "(" << footprints[a].pose.x << ", " << footprints[a].pose.y << ")";
      report_.push_back(at(world.now()) + "collision between " + world.vehicleName(a) + " and " + world.vehicleName(b) +
                        " at " + where.str());
    }
  touching_ = std::move(touching);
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
