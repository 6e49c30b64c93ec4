#pragma once
/// World's private state (World::Impl), shared by the files that implement World, one concern each: world.cpp
/// (the ODE world and stepping), walls.cpp, vehicles.cpp, contacts.cpp, pallets.cpp, odometry.cpp, ray_cast.cpp.
/// In src/, not installed: nothing outside the World sees ODE.
#include <map_processing/floorplan.h>
#include <map_processing/lane_graph.h>
#include <ode/ode.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ode_simulator/world.h"

namespace ode_simulator
{
struct World::Impl
{
  // Collision categories. Walls are never tested against walls (they are in a space of their own,
  // and no category bit lets them collide); wheels and casters only touch the floor, which is
  // tested directly, not through a space.
  static constexpr unsigned long kCatWall = 1;
  static constexpr unsigned long kCatChassis = 2;
  static constexpr unsigned long kCatPallet = 4;
  static constexpr unsigned long kCatRay = 8;
  static constexpr unsigned long kSolid = kCatWall | kCatChassis | kCatPallet;

  static constexpr int kMaxContacts = 4;
  static constexpr double kWallThickness = 0.1;
  static constexpr double kGroundClearance = 0.03;  ///< m under the chassis
  static constexpr double kCasterRadius = 0.05;
  static constexpr double kWheelMass = 2.0;
  static constexpr double kPalletThickness = 0.1;
  static constexpr double kPalletGap = 0.02;  ///< m between chassis top and a pallet on the lift (or on its legs)
  static constexpr double kLaserHeight = 0.3;
  /// A pair out of contact for less than this is still the same collision (contacts flicker).
  static constexpr double kCollisionRelease = 0.25;
  static constexpr std::size_t kWallOther = std::numeric_limits<std::size_t>::max();

  enum class GeomKind
  {
    Wall,
    Chassis,
    Pallet
  };
  /// What a geom is (its ODE user data): contacts and rays tell walls, vehicles and their pallets apart by it.
  struct GeomInfo
  {
    GeomKind kind = GeomKind::Wall;
    std::size_t vehicle = 0;  ///< Chassis, Pallet (the carrier)
  };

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
    map_processing::Point2 position;
    int pallet = -1;  ///< index in pallets, while one waits there
    double next_at = 0.0;
  };
  struct Truck
  {
    std::string name;
    map_processing::Point2 position;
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

  /// Height of a pallet's centre, carried or on its legs at a station.
  double carryHeight() const
  {
    return kGroundClearance + params.chassis_height_m + kPalletGap + 0.5 * kPalletThickness;
  }

  // walls.cpp
  /// static_space: a quadtree over the floorplan's extent.
  void createWallSpace(const map_processing::Floorplan& plan);
  /// Every room, obstacle and wall line of plan as boxes in static_space, and into boxes for drawing.
  void addWalls(const map_processing::Floorplan& plan, std::vector<Box>& boxes);
  void addWall(map_processing::Point2 a, map_processing::Point2 b, double offset, double extra_length,
               std::vector<Box>& boxes);
  void addPolygon(const map_processing::Polygon& polygon, bool blocked_inside, std::vector<Box>& boxes);

  // vehicles.cpp
  void addVehicle(std::size_t index, const Pose2& start);

  // contacts.cpp
  /// The contacts of one step: wheels and casters on the floor, chassis and pallets against walls and each other.
  void collide();
  void addContact(dContact& contact, dBodyID b1, dBodyID b2);
  void noteCollision(std::size_t a, std::size_t b, const dContactGeom& where);
  void solidContact(dGeomID o1, dGeomID o2);
  static void nearCallback(void* data, dGeomID o1, dGeomID o2);
  void floorContact(dGeomID sphere, double mu, double soft_cfm);
  std::pair<double, double> footprint(std::size_t v) const;
  void trackApproach();

  // pallets.cpp
  /// The loading stations and trucks of the graph.
  void addStations(const map_processing::LaneGraph& graph);
  /// A pallet at each loading station that is due one.
  void produce();
  void relinkPalletInfo();
  void attach(std::size_t v, int index);
  void finishLift(std::size_t v);

  // odometry.cpp
  void integrateOdometry(double h);

  // ray_cast.cpp
  /// The one ray every beam reuses.
  void createRay();
  void castRay(const double origin[3], const double dir[3], std::size_t self, double& best);
};

}  // namespace ode_simulator
