// Pallet logistics: loading stations producing pallets, the lift picking them up (an ODE fixed joint) and trucks
// counting them.
#include <warehouse_model/lift_rules.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "world_impl.h"

namespace ode_simulator
{
namespace
{
using map_processing::Point2;
}  // namespace

void World::Impl::addStations(const map_processing::LaneGraph& graph)
{
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Loading))
    loading.push_back({graph.node(id).name, graph.node(id).pallet_type, graph.node(id).position, -1, 0.0});
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Unloading))
    trucks.push_back({graph.node(id).name, graph.node(id).position});
  pallets.reserve(64);
}

void World::Impl::produce()
{
  for (std::size_t i = 0; i < loading.size(); ++i)
  {
    Loading& station = loading[i];
    if (station.pallet >= 0 || time < station.next_at - 1e-9)
      continue;
    Pallet pallet;
    pallet.id = next_pallet++;
    pallet.type = station.type;
    pallet.station = i;
    pallet.x = station.position.x;
    pallet.y = station.position.y;
    station.pallet = static_cast<int>(pallets.size());
    pallets.push_back(pallet);
    relinkPalletInfo();
    pallet_events.push_back({PalletEvent::Kind::Produced, pallet.id, pallet.type, station.name, 0, time});
  }
}

void World::Impl::relinkPalletInfo()
{
  for (Pallet& p : pallets)
    if (p.geom)
      dGeomSetData(p.geom, &p.info);
}

void World::Impl::attach(std::size_t v, int index)
{
  Vehicle& vehicle = vehicles[v];
  Pallet& p = pallets[index];
  p.carried = true;
  p.vehicle = v;
  p.info = {GeomKind::Pallet, v};
  p.body = dBodyCreate(world);
  // The lift centres the pallet on the vehicle, its length along the vehicle's (within lift_tolerance_m of the
  // centre, at any heading): the footprint the lanes and the scheduler are made for (map_processing's
  // load_length and load_width).
  const dReal* at = dBodyGetPosition(vehicle.chassis);
  dBodySetPosition(p.body, at[0], at[1], carryHeight());
  dBodySetRotation(p.body, dBodyGetRotation(vehicle.chassis));
  dMass mass;
  dMassSetBoxTotal(&mass, std::max(params.pallet_mass_kg, 1e-3), params.pallet_length_m, params.pallet_width_m,
                   kPalletThickness);
  dBodySetMass(p.body, &mass);
  dBodySetLinearVel(p.body, dBodyGetLinearVel(vehicle.chassis)[0], dBodyGetLinearVel(vehicle.chassis)[1], 0);
  p.geom = dCreateBox(dynamic_space, params.pallet_length_m, params.pallet_width_m, kPalletThickness);
  dGeomSetBody(p.geom, p.body);
  dGeomSetCategoryBits(p.geom, kCatPallet);
  dGeomSetCollideBits(p.geom, kSolid);
  dGeomSetData(p.geom, &p.info);
  p.joint = dJointCreateFixed(world, nullptr);
  dJointAttach(p.joint, vehicle.chassis, p.body);
  dJointSetFixed(p.joint);
  vehicle.pallet = index;
  vehicle.lift.loaded = true;
  vehicle.lift.pallet_type = p.type;
}

void World::Impl::finishLift(std::size_t v)
{
  Vehicle& vehicle = vehicles[v];
  LiftState& state = vehicle.lift;
  state.busy = false;
  const dReal* at = dBodyGetPosition(vehicle.chassis);
  const Point2 here{at[0], at[1]};
  std::string reason;
  if (vehicle.lift_up_target)
  {
    int found = -1;
    for (std::size_t i = 0; i < loading.size() && found < 0; ++i)
    {
      const int p = loading[i].pallet;
      if (p >= 0 && std::hypot(pallets[p].x - here.x, pallets[p].y - here.y) <= params.lift_tolerance_m)
        found = p;
    }
    reason = warehouse_model::liftRefusal(true, vehicle.pallet >= 0, found >= 0);
    if (reason.empty())
    {
      Loading& station = loading[pallets[found].station];
      station.pallet = -1;
      station.next_at = time + params.production_delay_s;
      attach(v, found);
      pallet_events.push_back(
        {PalletEvent::Kind::Picked, pallets[found].id, pallets[found].type, station.name, v, time});
    }
    state.up = vehicle.pallet >= 0;
  }
  else
  {
    const Truck* truck = nullptr;
    for (const Truck& t : trucks)
      if (map_processing::distance(t.position, here) <= params.truck_tolerance_m)
        truck = &t;
    reason = warehouse_model::liftRefusal(false, vehicle.pallet >= 0, truck != nullptr);
    if (reason.empty())
    {
      Pallet& p = pallets[vehicle.pallet];
      dJointDestroy(p.joint);
      dGeomDestroy(p.geom);
      dBodyDestroy(p.body);
      p.joint = nullptr;
      p.geom = nullptr;
      p.body = nullptr;
      p.carried = false;
      p.gone = true;
      pallet_events.push_back({PalletEvent::Kind::Delivered, p.id, p.type, truck->name, v, time});
      deliveries.push_back({truck->name, p.type, p.id, v, time});
      vehicle.pallet = -1;
      state.loaded = false;
      state.pallet_type.clear();
    }
    state.up = vehicle.pallet >= 0;
  }
  state.ok = reason.empty();
  state.reason = reason;
  lift_results.push_back({v, vehicle.lift_up_target, state.ok, reason, time, vehicle.lift_ref});
}

void World::lift(std::size_t v, bool up, std::uint64_t ref)
{
  Impl::Vehicle& vehicle = impl_->vehicles.at(v);
  if (vehicle.lift.busy)
  {
    impl_->lift_results.push_back({v, up, false, "lift busy", time_, ref});
    return;
  }
  vehicle.lift_ref = ref;
  vehicle.lift.busy = true;
  vehicle.lift_up_target = up;
  vehicle.lift_done_at = time_ + params_.lift_time_s;
  if (up)
    vehicle.lift.up = true;  // rising (a lowering lift with a pallet shows up until it is handed over)
}

const LiftState& World::liftState(std::size_t v) const
{
  return impl_->vehicles.at(v).lift;
}

std::vector<LiftResult> World::takeLiftResults()
{
  return std::exchange(impl_->lift_results, {});
}

std::vector<PalletEvent> World::takePalletEvents()
{
  return std::exchange(impl_->pallet_events, {});
}

const std::vector<warehouse_model::Delivery>& World::deliveries() const
{
  return impl_->deliveries;
}

std::vector<PalletView> World::pallets() const
{
  std::vector<PalletView> views;
  for (const Impl::Pallet& p : impl_->pallets)
  {
    if (p.gone)
      continue;
    PalletView view;
    view.pallet = p.id;
    view.pallet_type = p.type;
    view.carried = p.carried;
    view.vehicle = p.vehicle;
    view.box = {
      p.x, p.y, impl_->carryHeight(), 0.0, params_.pallet_length_m, params_.pallet_width_m, Impl::kPalletThickness};
    if (p.carried)
    {
      const dReal* pos = dBodyGetPosition(p.body);
      const dReal* r = dBodyGetRotation(p.body);
      view.box.x = pos[0];
      view.box.y = pos[1];
      view.box.z = pos[2];
      view.box.yaw = std::atan2(r[4], r[0]);
    }
    views.push_back(view);
  }
  return views;
}

}  // namespace ode_simulator
