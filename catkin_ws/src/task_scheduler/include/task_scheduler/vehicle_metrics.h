#pragma once
/// Per-vehicle time accounting for the supervisor (paper Table III's utilisation figures), on times passed in.
#include <cstddef>

namespace task_scheduler
{
/// What a vehicle is doing, as the supervisor sees it.
enum class Activity
{
  Idle,     ///< at its parking with no route left
  Moving,   ///< on a route and not waiting for the supervisor (driving, or handling a pallet at a station)
  Waiting,  ///< denied its next stage, waiting for the supervisor
  Offline   ///< marked offline
};

/// Accumulated times (seconds) and counts of one vehicle.
struct VehicleMetrics
{
  double idle_s = 0.0;
  double moving_s = 0.0;
  double waiting_s = 0.0;
  double offline_s = 0.0;
  double longest_wait_s = 0.0;  ///< longest single wait for the supervisor
  std::size_t grants = 0;
  std::size_t denials = 0;  ///< requests and re-checks denied
  std::size_t waits = 0;    ///< times it started waiting
};

/// Splits a vehicle's time between activities; the current activity counts up to the time read.
class ActivityClock
{
public:
  /// Starts in activity at time now.
  ActivityClock(Activity activity, double now) : activity_(activity), since_(now) {}
  /// The activity now.
  Activity activity() const { return activity_; }
  /// Switches activity at time now (a no-op for the same activity).
  void enter(Activity activity, double now);
  /// Counts a grant.
  void countGrant() { ++metrics_.grants; }
  /// Counts a denial.
  void countDenial() { ++metrics_.denials; }
  /// The totals, the current activity counted up to now.
  VehicleMetrics read(double now) const;

private:
  Activity activity_;
  double since_;
  VehicleMetrics metrics_;
};

}  // namespace task_scheduler
