// Contacts: the joints of each step (wheels and casters on the floor, chassis and pallets against walls and each
// other), the collision episodes they make, and the closest approach of two vehicles.
#include <map_processing/rectangle.h>

#include <algorithm>
#include <cmath>

#include "world_impl.h"

namespace ode_simulator
{
void World::Impl::collide()
{
  for (Vehicle& v : vehicles)
  {
    v.in_contact = false;
    for (dGeomID w : v.wheel_geoms)
      floorContact(w, params.wheel_friction, 1e-5);
    // Softer than the wheels: the drive wheels keep most of the load, hence their traction.
    for (dGeomID c : v.casters)
      floorContact(c, 0.0, 1e-4);
  }
  dSpaceCollide(dynamic_space, this, &nearCallback);
  for (Vehicle& v : vehicles)
  {
    dSpaceCollide2(v.box, reinterpret_cast<dGeomID>(static_space), this, &nearCallback);
    if (v.pallet >= 0)
      dSpaceCollide2(pallets[v.pallet].geom, reinterpret_cast<dGeomID>(static_space), this, &nearCallback);
  }
}

void World::Impl::floorContact(dGeomID sphere, double mu, double soft_cfm)
{
  dContact contact;
  if (dCollide(sphere, ground, 1, &contact.geom, sizeof(dContact)) == 0)
    return;
  contact.surface.mode = dContactApprox1 | dContactSoftCFM;
  contact.surface.mu = mu;
  contact.surface.soft_cfm = soft_cfm;
  addContact(contact, dGeomGetBody(sphere), nullptr);
}

void World::Impl::nearCallback(void* data, dGeomID o1, dGeomID o2)
{
  static_cast<Impl*>(data)->solidContact(o1, o2);
}

/// Chassis or carried pallet against a wall or another vehicle's chassis or pallet.
void World::Impl::solidContact(dGeomID o1, dGeomID o2)
{
  const GeomInfo* i1 = static_cast<const GeomInfo*>(dGeomGetData(o1));
  const GeomInfo* i2 = static_cast<const GeomInfo*>(dGeomGetData(o2));
  const bool wall1 = i1->kind == GeomKind::Wall, wall2 = i2->kind == GeomKind::Wall;
  if (wall1 && wall2)
    return;
  if (!wall1 && !wall2 && i1->vehicle == i2->vehicle)
    return;  // a vehicle and the pallet it carries
  dContact contact[kMaxContacts];
  const int n = dCollide(o1, o2, kMaxContacts, &contact[0].geom, sizeof(dContact));
  if (n == 0)
    return;
  for (int k = 0; k < n; ++k)
  {
    contact[k].surface.mode = dContactApprox1 | dContactSoftCFM;
    contact[k].surface.mu = 0.3;
    contact[k].surface.soft_cfm = 1e-4;
    addContact(contact[k], dGeomGetBody(o1), dGeomGetBody(o2));
  }
  if (wall1 || wall2)
    noteCollision(wall1 ? i2->vehicle : i1->vehicle, kWallOther, contact[0].geom);
  else
    noteCollision(i1->vehicle, i2->vehicle, contact[0].geom);
}

void World::Impl::noteCollision(std::size_t a, std::size_t b, const dContactGeom& where)
{
  vehicles[a].in_contact = true;
  if (b != kWallOther)
  {
    vehicles[b].in_contact = true;
    if (b < a)
      std::swap(a, b);
  }
  auto it = touching.find({a, b});
  if (it == touching.end() || time - it->second > kCollisionRelease)
  {
    Collision c;
    c.vehicle = a;
    c.wall = b == kWallOther;
    c.other = c.wall ? 0 : b;
    c.x = where.pos[0];
    c.y = where.pos[1];
    c.time = time;
    collisions.push_back(c);
  }
  touching[{a, b}] = time;
}

void World::Impl::addContact(dContact& contact, dBodyID b1, dBodyID b2)
{
  dJointID j = dJointCreateContact(world, contacts, &contact);
  dJointAttach(j, b1, b2);
}

/// sits centred and aligned on it).
std::pair<double, double> World::Impl::footprint(std::size_t v) const
{
  if (vehicles[v].pallet < 0)
    return {params.chassis_length_m, params.chassis_width_m};
  return {std::max(params.chassis_length_m, params.pallet_length_m),
          std::max(params.chassis_width_m, params.pallet_width_m)};
}

/// Updates closest with the vehicles' footprints now, loads included (pairs whose centres are within reach only).
void World::Impl::trackApproach()
{
  const double reach = std::hypot(std::max(params.chassis_length_m, params.pallet_length_m),
                                  std::max(params.chassis_width_m, params.pallet_width_m)) +
                       1.0;
  for (std::size_t i = 0; i < vehicles.size(); ++i)
  {
    const dReal* pi = dGeomGetPosition(vehicles[i].box);
    const dReal* ri = dGeomGetRotation(vehicles[i].box);
    const auto [li, wi] = footprint(i);
    for (std::size_t j = i + 1; j < vehicles.size(); ++j)
    {
      const dReal* pj = dGeomGetPosition(vehicles[j].box);
      if (std::hypot(pi[0] - pj[0], pi[1] - pj[1]) > reach)
        continue;
      const dReal* rj = dGeomGetRotation(vehicles[j].box);
      const auto [lj, wj] = footprint(j);
      const double gap =
        map_processing::rectangleGap(map_processing::rectangleAt({pi[0], pi[1]}, std::atan2(ri[4], ri[0]), li, wi),
                                     map_processing::rectangleAt({pj[0], pj[1]}, std::atan2(rj[4], rj[0]), lj, wj));
      if (gap < closest.gap)
        closest = {gap, i, j, 0.5 * (pi[0] + pj[0]), 0.5 * (pi[1] + pj[1]), time};
    }
  }
}

const Approach& World::closestApproach() const
{
  return impl_->closest;
}

bool World::inContact(std::size_t v) const
{
  return impl_->vehicles.at(v).in_contact;
}

std::vector<Collision> World::takeCollisions()
{
  return std::exchange(impl_->collisions, {});
}

}  // namespace ode_simulator
