// Wheel odometry: what the wheels' encoders see (the hinges' angle rates), integrated from the start pose, so it
// drifts with slip as a real vehicle's does.
#include <cmath>

#include "world_impl.h"

namespace ode_simulator
{
void World::Impl::integrateOdometry(double h)
{
  const double r = params.wheel_radius_m;
  for (Vehicle& v : vehicles)
  {
    const double left = dJointGetHingeAngleRate(v.hinges[0]);
    const double right = dJointGetHingeAngleRate(v.hinges[1]);
    v.odom_twist.linear = 0.5 * r * (left + right);
    v.odom_twist.angular = r * (right - left) / params.wheel_track_m;
    const double mid = v.odom.yaw + 0.5 * v.odom_twist.angular * h;
    v.odom.x += v.odom_twist.linear * std::cos(mid) * h;
    v.odom.y += v.odom_twist.linear * std::sin(mid) * h;
    v.odom.yaw = map_processing::wrapAngle(v.odom.yaw + v.odom_twist.angular * h);
  }
}

Pose2 World::odomPose(std::size_t v) const
{
  return impl_->vehicles.at(v).odom;
}

Twist2 World::odomTwist(std::size_t v) const
{
  return impl_->vehicles.at(v).odom_twist;
}

}  // namespace ode_simulator
