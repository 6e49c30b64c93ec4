#include "task_scheduler/vehicle_metrics.h"

#include <algorithm>

namespace task_scheduler
{
namespace
{
void add(VehicleMetrics& metrics, Activity activity, double seconds)
{
  seconds = std::max(0.0, seconds);
  switch (activity)
  {
    case Activity::Idle:
      metrics.idle_s += seconds;
      break;
    case Activity::Moving:
      metrics.moving_s += seconds;
      break;
    case Activity::Waiting:
      metrics.waiting_s += seconds;
      metrics.longest_wait_s = std::max(metrics.longest_wait_s, seconds);
      break;
    case Activity::Offline:
      metrics.offline_s += seconds;
      break;
  }
}

}  // namespace

void ActivityClock::enter(Activity activity, double now)
{
  if (activity == activity_)
    return;
  add(metrics_, activity_, now - since_);
  if (activity == Activity::Waiting)
    ++metrics_.waits;
  activity_ = activity;
  since_ = now;
}

VehicleMetrics ActivityClock::read(double now) const
{
  VehicleMetrics metrics = metrics_;
  add(metrics, activity_, now - since_);
  return metrics;
}

}  // namespace task_scheduler
