// The laser: ODE rays from the chassis centre at laser height against walls and other vehicles.
#include <algorithm>
#include <cmath>
#include <limits>

#include "world_impl.h"

namespace ode_simulator
{
void World::Impl::createRay()
{
  ray = dCreateRay(nullptr, params.laser_range_m);
  dGeomSetCategoryBits(ray, kCatRay);
  dGeomSetCollideBits(ray, kSolid);
  dGeomRaySetFirstContact(ray, 0);
  dGeomRaySetBackfaceCull(ray, 0);
  dGeomRaySetClosestHit(ray, 1);
}

void World::Impl::castRay(const double origin[3], const double dir[3], std::size_t self, double& best)
{
  dGeomRaySet(ray, origin[0], origin[1], origin[2], dir[0], dir[1], dir[2]);
  struct Query
  {
    Impl* impl;
    std::size_t self;
    double best;
  } query{this, self, best};
  auto callback = [](void* data, dGeomID o1, dGeomID o2)
  {
    Query& q = *static_cast<Query*>(data);
    const dGeomID other = o1 == q.impl->ray ? o2 : o1;
    const GeomInfo* info = static_cast<const GeomInfo*>(dGeomGetData(other));
    if (info->kind != GeomKind::Wall && info->vehicle == q.self)
      return;
    dContactGeom hit;
    if (dCollide(q.impl->ray, other, 1, &hit, sizeof(dContactGeom)) > 0)
      q.best = std::min(q.best, static_cast<double>(hit.depth));
  };
  dSpaceCollide2(ray, reinterpret_cast<dGeomID>(static_space), &query, callback);
  dSpaceCollide2(ray, reinterpret_cast<dGeomID>(dynamic_space), &query, callback);
  best = query.best;
}

Scan World::scan(std::size_t v) const
{
  Scan scan;
  const Pose2 pose = truePose(v);
  const int beams = params_.laser_beams;
  scan.angle_min = -0.5 * params_.laser_fov_rad;
  scan.angle_increment = beams > 1 ? params_.laser_fov_rad / (beams - 1) : 0.0;
  scan.range_max = params_.laser_range_m;
  scan.ranges.resize(beams);
  const double origin[3] = {pose.x, pose.y, Impl::kLaserHeight};
  for (int i = 0; i < beams; ++i)
  {
    const double angle = pose.yaw + scan.angle_min + i * scan.angle_increment;
    const double dir[3] = {std::cos(angle), std::sin(angle), 0.0};
    double best = std::numeric_limits<double>::infinity();
    impl_->castRay(origin, dir, v, best);
    scan.ranges[i] = static_cast<float>(std::isfinite(best) ? best : params_.laser_range_m + 1.0);
  }
  return scan;
}

}  // namespace ode_simulator
