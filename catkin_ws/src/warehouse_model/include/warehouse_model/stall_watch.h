#pragma once
/// The monitors' deadlock rule (warehousim's Monitor, warehouse_status): missions left and no vehicle moving for
/// timeout_s. The time counts from the later of the last movement and the moment there was work again: a fleet
/// idle for want of orders is not stuck the instant an order comes (lifelong runs, orders while running).
#include <algorithm>

namespace warehouse_model
{
class StallWatch
{
public:
  explicit StallWatch(double timeout_s) : timeout_s_(timeout_s) {}

  /// One check at now. last_activity: when a vehicle last moved or lifted. @return true when a stall begins (once per
  /// stall: the next one needs movement or an end of the work first).
  bool check(double now, bool missions_left, double last_activity)
  {
    if (missions_left && !had_work_)
      work_since_ = now;
    had_work_ = missions_left;
    const bool stuck = missions_left && now - std::max(last_activity, work_since_) > timeout_s_;
    const bool begins = stuck && !stalled_;
    stalled_ = stuck;
    return begins;
  }
  bool stalled() const { return stalled_; }

private:
  double timeout_s_;
  bool had_work_ = false;
  double work_since_ = 0.0;
  bool stalled_ = false;
};

}  // namespace warehouse_model
