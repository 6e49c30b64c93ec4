#include "ode_simulator/world.h"

#include <map_processing/rectangle.h>
#include <ode/ode.h>
#include <warehouse_model/lift_rules.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace ode_simulator
{
namespace
{
using map_processing::Point2;

// Collision categories. Walls are never tested against walls (they are in a space of their own,
// and no category bit lets them collide); wheels and casters only touch the floor, which is
// tested directly, not through a space.
constexpr unsigned long kCatWall = 1;
constexpr unsigned long kCatChassis = 2;
constexpr unsigned long kCatPallet = 4;
constexpr unsigned long kCatRay = 8;
constexpr unsigned long kSolid = kCatWall | kCatChassis | kCatPallet;

constexpr int kMaxContacts = 4;
constexpr double kWallThickness = 0.1;
constexpr double kGroundClearance = 0.03;  ///< m under the chassis
constexpr double kCasterRadius = 0.05;
constexpr double kWheelMass = 2.0;
constexpr double kPalletThickness = 0.1;
constexpr double kPalletGap = 0.02;  ///< m between chassis top and a pallet on the lift (or on its legs)
constexpr double kLaserHeight = 0.3;
/// A pair out of contact for less than this is still the same collision (contacts flicker).
constexpr double kCollisionRelease = 0.25;
constexpr std::size_t kWallOther = std::numeric_limits<std::size_t>::max();

void initOde()
{
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

enum class GeomKind
{
  Wall,
  Chassis,
  Pallet
};

struct GeomInfo
{
  GeomKind kind = GeomKind::Wall;
  std::size_t vehicle = 0;  ///< Chassis, Pallet (the carrier)
};

double polygonArea(const map_processing::Polygon& polygon)
{
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    area += map_processing::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * area;
}

/// Heading along arc a when leaving node n.
double headingFrom(const map_processing::LaneGraph& graph, map_processing::ArcId a, map_processing::NodeId n)
{
  const map_processing::LaneArc& arc = graph.arc(a);
  if (arc.points.size() < 2)
    return 0.0;
  const Point2 d = arc.from == n ? arc.points[1] - arc.points[0]
                                 : arc.points[arc.points.size() - 2] - arc.points[arc.points.size() - 1];
  return std::atan2(d.y, d.x);
}

}  // namespace

std::vector<Pose2> startPoses(const map_processing::LaneGraph& graph, std::size_t count, double spacing)
{
  std::vector<Pose2> starts;
  const std::vector<map_processing::NodeId> docks = graph.stations(map_processing::NodeKind::Dock);
  if (count == 0)
    count = docks.size();
  auto free = [&](Point2 p)
  {
    for (const Pose2& s : starts)
      if (std::hypot(s.x - p.x, s.y - p.y) < spacing)
        return false;
    for (const map_processing::LaneNode& n : graph.nodes())
      if (n.kind != map_processing::NodeKind::Intersection && map_processing::distance(n.position, p) < spacing)
        return false;  // keep stations reachable
    return true;
  };
  for (std::size_t i = 0; i < docks.size() && starts.size() < count; ++i)
  {
    const map_processing::LaneNode& dock = graph.node(docks[i]);
    const auto& out = graph.outArcs(docks[i]);
    starts.push_back({dock.position.x, dock.position.y, out.empty() ? 0.0 : headingFrom(graph, out.front(), dock.id)});
  }
  // Extra vehicles: intersections first, then points along the lanes every spacing metres.
  for (const map_processing::LaneNode& n : graph.nodes())
    if (starts.size() < count && n.kind == map_processing::NodeKind::Intersection && free(n.position) &&
        !graph.outArcs(n.id).empty())
      starts.push_back({n.position.x, n.position.y, headingFrom(graph, graph.outArcs(n.id).front(), n.id)});
  for (const map_processing::LaneArc& arc : graph.arcs())
    for (std::size_t i = 0; i + 1 < arc.points.size() && starts.size() < count; ++i)
    {
      const Point2 a = arc.points[i], d = arc.points[i + 1] - a;
      const double length = map_processing::norm(d);
      for (double s = 0.5 * spacing; s < length && starts.size() < count; s += spacing)
      {
        const Point2 p = a + (s / length) * d;
        if (free(p))
          starts.push_back({p.x, p.y, std::atan2(d.y, d.x)});
      }
    }
  if (starts.size() < count)
    throw std::invalid_argument("ode_simulator: room for only " + std::to_string(starts.size()) + " of " +
                                std::to_string(count) + " vehicles on the lane graph");
  return starts;
}

struct World::Impl
{
  struct Vehicle
  {
    dBodyID chassis = nullptr;
    dBodyID wheels[2] = {nullptr, nullptr};  ///< left, right
    dJointID hinges[2] = {nullptr, nullptr};
    dGeomID box = nullptr;
    dGeomID wheel_geoms[2] = {nullptr, nullptr};
    dGeomID casters[2] = {nullptr, nullptr};
    GeomInfo info;
    Pose2 odom;
    Twist2 odom_twist;
    LiftState lift;
    bool lift_up_target = false;
    std::uint64_t lift_ref = 0;
    double lift_done_at = 0.0;
    int pallet = -1;  ///< index in pallets, if carried
    bool in_contact = false;
  };
  struct Pallet
  {
    int id = -1;
    std::string type;
    std::size_t station = 0;
    double x = 0.0, y = 0.0;  ///< on the floor
    bool carried = false;
    bool gone = false;  ///< delivered
    std::size_t vehicle = 0;
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    dJointID joint = nullptr;
    GeomInfo info;
  };
  struct Loading
  {
    std::string name, type;
    Point2 position;
    int pallet = -1;  ///< index in pallets, while one waits there
    double next_at = 0.0;
  };
  struct Truck
  {
    std::string name;
    Point2 position;
  };

  const WorldParams& params;
  dWorldID world = nullptr;
  dSpaceID static_space = nullptr;
  dSpaceID dynamic_space = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID ground = nullptr;
  dGeomID ray = nullptr;
  unsigned long seed = 0;
  std::vector<dGeomID> wall_geoms;
  GeomInfo wall_info;
  std::vector<Vehicle> vehicles;  // never resized after construction: geoms point into it
  std::vector<Pallet> pallets;    // reserved; pointers to info are refreshed when it grows
  std::vector<Loading> loading;
  std::vector<Truck> trucks;
  std::vector<Collision> collisions;
  Approach closest;
  std::vector<LiftResult> lift_results;
  std::vector<PalletEvent> pallet_events;
  std::vector<warehouse_model::Delivery> deliveries;
  std::map<std::pair<std::size_t, std::size_t>, double> touching;  ///< pair -> last contact time
  double time = 0.0;
  int next_pallet = 0;

  explicit Impl(const WorldParams& p) : params(p) {}

  double carryHeight() const
  {
    return kGroundClearance + params.chassis_height_m + kPalletGap + 0.5 * kPalletThickness;
  }

  void addWall(Point2 a, Point2 b, double offset, double extra_length, std::vector<Box>& boxes)
  {
    const Point2 d = b - a;
    const double length = map_processing::norm(d);
    if (length < 1e-6)
      return;
    const Point2 normal{-d.y / length, d.x / length};  // left of a -> b
    const Point2 centre = 0.5 * (a + b) + offset * normal;
    Box box{centre.x,
            centre.y,
            0.5 * params.wall_height_m,
            std::atan2(d.y, d.x),
            length + extra_length,
            kWallThickness,
            params.wall_height_m};
    dGeomID g = dCreateBox(static_space, box.length, box.width, box.height);
    dGeomSetPosition(g, box.x, box.y, box.z);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, box.yaw);
    dGeomSetRotation(g, r);
    dGeomSetCategoryBits(g, kCatWall);
    dGeomSetCollideBits(g, 0);
    dGeomSetData(g, &wall_info);
    wall_geoms.push_back(g);
    boxes.push_back(box);
  }

  /// Area walls: each edge a thin box on the blocked side, so the free side's surface is the edge.
  void addPolygon(const map_processing::Polygon& polygon, bool blocked_inside, std::vector<Box>& boxes)
  {
    const bool ccw = polygonArea(polygon) > 0.0;  // interior on the left of each edge
    const double offset = 0.5 * kWallThickness * ((ccw == blocked_inside) ? 1.0 : -1.0);
    for (std::size_t i = 0; i < polygon.size(); ++i)
      addWall(polygon[i], polygon[(i + 1) % polygon.size()], offset, 0.0, boxes);
  }

  void addVehicle(std::size_t index, const Pose2& start)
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

  void addContact(dContact& contact, dBodyID b1, dBodyID b2)
  {
    dJointID j = dJointCreateContact(world, contacts, &contact);
    dJointAttach(j, b1, b2);
  }

  void noteCollision(std::size_t a, std::size_t b, const dContactGeom& where)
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

  /// Chassis or carried pallet against a wall or another vehicle's chassis or pallet.
  void solidContact(dGeomID o1, dGeomID o2)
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

  static void nearCallback(void* data, dGeomID o1, dGeomID o2) { static_cast<Impl*>(data)->solidContact(o1, o2); }

  void floorContact(dGeomID sphere, double mu, double soft_cfm)
  {
    dContact contact;
    if (dCollide(sphere, ground, 1, &contact.geom, sizeof(dContact)) == 0)
      return;
    contact.surface.mode = dContactApprox1 | dContactSoftCFM;
    contact.surface.mu = mu;
    contact.surface.soft_cfm = soft_cfm;
    addContact(contact, dGeomGetBody(sphere), nullptr);
  }

  /// The footprint of vehicle v: its chassis, or the larger of chassis and pallet while it carries one (the pallet
  /// sits centred and aligned on it).
  std::pair<double, double> footprint(std::size_t v) const
  {
    if (vehicles[v].pallet < 0)
      return {params.chassis_length_m, params.chassis_width_m};
    return {std::max(params.chassis_length_m, params.pallet_length_m),
            std::max(params.chassis_width_m, params.pallet_width_m)};
  }

  /// Updates closest with the vehicles' footprints now, loads included (pairs whose centres are within reach only).
  void trackApproach()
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

  void collide()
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

  void produce()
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

  void relinkPalletInfo()
  {
    for (Pallet& p : pallets)
      if (p.geom)
        dGeomSetData(p.geom, &p.info);
  }

  void attach(std::size_t v, int index)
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

  void finishLift(std::size_t v)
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

  void integrateOdometry(double h)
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

  void castRay(const double origin[3], const double dir[3], std::size_t self, double& best)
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
};

World::World(const map_processing::Floorplan& plan, const map_processing::LaneGraph& graph, const WorldParams& params,
             const std::vector<Pose2>& starts)
  : params_(params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("ode_simulator: " + invalid);
  initOde();
  impl_ = std::make_unique<Impl>(params_);
  Impl& w = *impl_;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -9.81);
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, 1e-5);
  dWorldSetQuickStepNumIterations(w.world, params.solver_iterations);
  dWorldSetContactMaxCorrectingVel(w.world, 1.0);
  dWorldSetContactSurfaceLayer(w.world, 0.001);

  // Static geometry: a quadtree over the floorplan's extent (collide2 of one geom with it only
  // visits the blocks it overlaps).
  double lo_x = 0.0, lo_y = 0.0, hi_x = 1.0, hi_y = 1.0;
  bool first = true;
  auto extend = [&](const std::vector<Point2>& points)
  {
    for (const Point2& p : points)
    {
      lo_x = first ? p.x : std::min(lo_x, p.x);
      lo_y = first ? p.y : std::min(lo_y, p.y);
      hi_x = first ? p.x : std::max(hi_x, p.x);
      hi_y = first ? p.y : std::max(hi_y, p.y);
      first = false;
    }
  };
  for (const auto& room : plan.rooms)
    extend(room);
  for (const auto& obstacle : plan.obstacles)
    extend(obstacle);
  for (const auto& line : plan.wall_lines)
    extend(line);
  const dVector3 centre = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.5 * params.wall_height_m, 0};
  const dVector3 extents = {hi_x - lo_x + 2.0, hi_y - lo_y + 2.0, params.wall_height_m + 1.0, 0};
  w.static_space = dQuadTreeSpaceCreate(nullptr, centre, extents, 6);
  w.dynamic_space = dHashSpaceCreate(nullptr);
  dHashSpaceSetLevels(w.dynamic_space, -1, 2);
  w.contacts = dJointGroupCreate(0);
  w.ground = dCreatePlane(nullptr, 0, 0, 1, 0);
  w.ray = dCreateRay(nullptr, params.laser_range_m);
  dGeomSetCategoryBits(w.ray, kCatRay);
  dGeomSetCollideBits(w.ray, kSolid);
  dGeomRaySetFirstContact(w.ray, 0);
  dGeomRaySetBackfaceCull(w.ray, 0);
  dGeomRaySetClosestHit(w.ray, 1);

  for (const auto& room : plan.rooms)
    w.addPolygon(room, false, wall_boxes_);
  for (const auto& obstacle : plan.obstacles)
    w.addPolygon(obstacle, true, wall_boxes_);
  for (const auto& line : plan.wall_lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      w.addWall(line[i], line[i + 1], 0.0, kWallThickness, wall_boxes_);

  w.vehicles.resize(starts.size());
  for (std::size_t v = 0; v < starts.size(); ++v)
    w.addVehicle(v, starts[v]);
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Loading))
    w.loading.push_back({graph.node(id).name, graph.node(id).pallet_type, graph.node(id).position, -1, 0.0});
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Unloading))
    w.trucks.push_back({graph.node(id).name, graph.node(id).position});
  w.pallets.reserve(64);
  w.produce();
}

World::~World()
{
  if (!impl_)
    return;
  dJointGroupDestroy(impl_->contacts);
  dGeomDestroy(impl_->ray);
  dGeomDestroy(impl_->ground);
  for (auto& v : impl_->vehicles)
    for (int i = 0; i < 2; ++i)
    {
      dGeomDestroy(v.wheel_geoms[i]);
      dGeomDestroy(v.casters[i]);
    }
  dSpaceDestroy(impl_->dynamic_space);  // destroys the geoms in it (cleanup mode is on by default)
  dSpaceDestroy(impl_->static_space);
  dWorldDestroy(impl_->world);  // and the bodies and joints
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

void World::step(double dt)
{
  if (!(dt > 0.0))
    return;
  Impl& w = *impl_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / params_.step_s - 1e-9)));
  const double h = dt / n;
  // ODE's QuickStep shuffles constraints with one global generator: keep our own sequence, so a
  // world's trajectory does not depend on other worlds stepped in the same process.
  const unsigned long outer_seed = dRandGetSeed();
  dRandSetSeed(w.seed);
  for (int i = 0; i < n; ++i)
  {
    w.time = time_;
    w.produce();
    for (std::size_t v = 0; v < w.vehicles.size(); ++v)
      if (w.vehicles[v].lift.busy && time_ >= w.vehicles[v].lift_done_at - 1e-9)
        w.finishLift(v);
    w.collide();
    dWorldQuickStep(w.world, h);
    dJointGroupEmpty(w.contacts);
    w.integrateOdometry(h);
    time_ += h;
    w.time = time_;
    w.trackApproach();
  }
  w.seed = dRandGetSeed();
  dRandSetSeed(outer_seed);
  w.time = time_;
}

const Approach& World::closestApproach() const
{
  return impl_->closest;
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

Pose2 World::odomPose(std::size_t v) const
{
  return impl_->vehicles.at(v).odom;
}

Twist2 World::odomTwist(std::size_t v) const
{
  return impl_->vehicles.at(v).odom_twist;
}

const LiftState& World::liftState(std::size_t v) const
{
  return impl_->vehicles.at(v).lift;
}

bool World::inContact(std::size_t v) const
{
  return impl_->vehicles.at(v).in_contact;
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
  const double origin[3] = {pose.x, pose.y, kLaserHeight};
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

std::vector<Collision> World::takeCollisions()
{
  return std::exchange(impl_->collisions, {});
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

Box World::chassis(std::size_t v) const
{
  const Impl::Vehicle& vehicle = impl_->vehicles.at(v);
  const dReal* p = dGeomGetPosition(vehicle.box);
  const Pose2 pose = truePose(v);
  return {p[0], p[1], p[2], pose.yaw, params_.chassis_length_m, params_.chassis_width_m, params_.chassis_height_m};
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
    view.box = {p.x, p.y, impl_->carryHeight(), 0.0, params_.pallet_length_m, params_.pallet_width_m, kPalletThickness};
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
