#pragma once
/// The odometry poses of the last few seconds by their stamps, so that a pose fix is fused at the instant it was
/// taken rather than when it arrives. A fix is late by its transport and the receiver's queue (0.1-0.15 s of
/// simulated time under load); fused as if taken now, it drags the estimate back by what the vehicle turned
/// meanwhile, 0.15 rad in a turn in place, and the fixes after it are then refused as outliers for seconds.
#include <deque>
#include <optional>

#include "agv_controller/planar.h"

namespace agv_controller
{
class OdomHistory
{
public:
  explicit OdomHistory(double span_s = 2.0) : span_s_(span_s) {}

  /// An odometry pose stamped stamp (s); stamps going back in time restart the history.
  void add(double stamp, const Pose2& odom_pose);
  /// The odometry pose at stamp: interpolated between the two readings around it, the latest for a stamp after it;
  /// nothing for a stamp before the oldest reading kept, or with no reading yet.
  std::optional<Pose2> at(double stamp) const;

private:
  struct Reading
  {
    double stamp;
    Pose2 pose;
  };
  double span_s_;
  std::deque<Reading> readings_;
};

}  // namespace agv_controller
