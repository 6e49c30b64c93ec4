// The vehicles: chassis, casters and driven wheels as ODE bodies, their wheel motors, their true state.
#include <algorithm>
#include <cmath>

#include "world_impl.h"

namespace ode_simulator
{
void World::Impl::addVehicle(std::size_t index, const Pose2& start)
{
  Vehicle& v = vehicles[index];
  v.info = {GeomKind::Chassis, index};
  const double r = params.wheel_radius_m;
  dMatrix3 rot;
  dRFromAxisAndAngle(rot, 0, 0, 1, start.yaw);
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);

  // The body's centre of mass is at axle height (batteries and drive low): a stable chassis.
  v.chassis = dBodyCreate(world);
  dBodySetPosition(v.chassis, start.x, start.y, r);
  dBodySetRotation(v.chassis, rot);
  dMass mass;
  dMassSetBoxTotal(&mass, params.chassis_mass_kg - 2.0 * kWheelMass, params.chassis_length_m, params.chassis_width_m,
                   params.chassis_height_m);
  dBodySetMass(v.chassis, &mass);
  v.box = dCreateBox(dynamic_space, params.chassis_length_m, params.chassis_width_m, params.chassis_height_m);
  dGeomSetBody(v.box, v.chassis);
  dGeomSetOffsetPosition(v.box, 0, 0, kGroundClearance + 0.5 * params.chassis_height_m - r);
  dGeomSetCategoryBits(v.box, kCatChassis);
  dGeomSetCollideBits(v.box, kSolid);
  dGeomSetData(v.box, &v.info);

  // Frictionless casters front and back carry part of the weight; they only touch the floor.
  for (int i = 0; i < 2; ++i)
  {
    v.casters[i] = dCreateSphere(nullptr, kCasterRadius);
    dGeomSetBody(v.casters[i], v.chassis);
    const double x = (i == 0 ? 1.0 : -1.0) * (0.5 * params.chassis_length_m - kCasterRadius - 0.03);
    dGeomSetOffsetPosition(v.casters[i], x, 0, kCasterRadius - r);
  }

  // Two driven wheels (spheres: one contact point, cheap and robust) on hinges about the lateral axis.
  for (int i = 0; i < 2; ++i)
  {
    const double side = (i == 0 ? 0.5 : -0.5) * params.wheel_track_m;  // left is +y
    const double wx = start.x - s * side, wy = start.y + c * side;
    v.wheels[i] = dBodyCreate(world);
    dBodySetPosition(v.wheels[i], wx, wy, r);
    dBodySetRotation(v.wheels[i], rot);
    dMass wheel_mass;
    dMassSetSphereTotal(&wheel_mass, kWheelMass, r);
    dBodySetMass(v.wheels[i], &wheel_mass);
    v.wheel_geoms[i] = dCreateSphere(nullptr, r);
    dGeomSetBody(v.wheel_geoms[i], v.wheels[i]);
    // body0 = wheel, body1 = chassis: the angle rate and the motor speed are the wheel's, relative to
    // the chassis, about +y (forward rolling), like an encoder's.
    v.hinges[i] = dJointCreateHinge(world, nullptr);
    dJointAttach(v.hinges[i], v.wheels[i], v.chassis);
    dJointSetHingeAnchor(v.hinges[i], wx, wy, r);
    dJointSetHingeAxis(v.hinges[i], -s, c, 0);
    dJointSetHingeParam(v.hinges[i], dParamFMax, params.wheel_torque_nm);
    dJointSetHingeParam(v.hinges[i], dParamVel, 0.0);
  }
}

std::size_t World::vehicleCount() const
{
  return impl_->vehicles.size();
}

void World::setWheelSpeeds(std::size_t v, double left, double right)
{
  Impl::Vehicle& vehicle = impl_->vehicles.at(v);
  const double m = params_.max_wheel_speed;
  dJointSetHingeParam(vehicle.hinges[0], dParamVel, std::clamp(left, -m, m));
  dJointSetHingeParam(vehicle.hinges[1], dParamVel, std::clamp(right, -m, m));
}

void World::setTwist(std::size_t v, Twist2 twist)
{
  const double r = params_.wheel_radius_m, half = 0.5 * params_.wheel_track_m;
  double left = (twist.linear - twist.angular * half) / r;
  double right = (twist.linear + twist.angular * half) / r;
  const double biggest = std::max(std::fabs(left), std::fabs(right));
  if (biggest > params_.max_wheel_speed)
  {
    left *= params_.max_wheel_speed / biggest;
    right *= params_.max_wheel_speed / biggest;
  }
  setWheelSpeeds(v, left, right);
}

Pose2 World::truePose(std::size_t v) const
{
  const dBodyID b = impl_->vehicles.at(v).chassis;
  const dReal* p = dBodyGetPosition(b);
  const dReal* r = dBodyGetRotation(b);
  return {p[0], p[1], std::atan2(r[4], r[0])};
}

Twist2 World::trueTwist(std::size_t v) const
{
  const dBodyID b = impl_->vehicles.at(v).chassis;
  const Pose2 pose = truePose(v);
  const dReal* lin = dBodyGetLinearVel(b);
  const dReal* ang = dBodyGetAngularVel(b);
  return {lin[0] * std::cos(pose.yaw) + lin[1] * std::sin(pose.yaw), ang[2]};
}

Box World::chassis(std::size_t v) const
{
  const Impl::Vehicle& vehicle = impl_->vehicles.at(v);
  const dReal* p = dGeomGetPosition(vehicle.box);
  const Pose2 pose = truePose(v);
  return {p[0], p[1], p[2], pose.yaw, params_.chassis_length_m, params_.chassis_width_m, params_.chassis_height_m};
}

}  // namespace ode_simulator
