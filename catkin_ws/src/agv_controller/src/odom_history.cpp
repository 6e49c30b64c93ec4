#include "agv_controller/odom_history.h"

namespace agv_controller
{
void OdomHistory::add(double stamp, const Pose2& odom_pose)
{
  if (!readings_.empty() && stamp < readings_.back().stamp)
    readings_.clear();  // a clock restarted (a bag looped, a simulator reset): the old stamps mean nothing now
  readings_.push_back({stamp, odom_pose});
  while (readings_.size() > 2 && readings_[1].stamp < stamp - span_s_)
    readings_.pop_front();
}

std::optional<Pose2> OdomHistory::at(double stamp) const
{
  if (readings_.empty() || stamp < readings_.front().stamp)
    return std::nullopt;
  if (stamp >= readings_.back().stamp)
    return readings_.back().pose;
  std::size_t i = readings_.size() - 1;
  while (readings_[i - 1].stamp > stamp)
    --i;
  const Reading& a = readings_[i - 1];
  const Reading& b = readings_[i];
  const double t = b.stamp > a.stamp ? (stamp - a.stamp) / (b.stamp - a.stamp) : 1.0;
  return Pose2{a.pose.x + t * (b.pose.x - a.pose.x), a.pose.y + t * (b.pose.y - a.pose.y),
               wrapAngle(a.pose.yaw + t * wrapAngle(b.pose.yaw - a.pose.yaw))};
}

}  // namespace agv_controller
