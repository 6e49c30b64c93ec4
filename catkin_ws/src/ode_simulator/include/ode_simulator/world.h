#pragma once
/// The physics world of ode_simulator (ODE): floor, walls and obstacles of a floorplan, Kiva-like
/// differential-drive AGVs with a lift, pallets appearing at loading stations and counted by trucks.
/// No ROS and no wall clock: time is the sum of the steps it is given.
#include <map_processing/fleet.h>
#include <map_processing/floorplan.h>
#include <map_processing/lane_graph.h>
#include <warehouse_geometry/planar.h>
#include <warehouse_model/delivery.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ode_simulator/world_params.h"

namespace ode_simulator
{
/// A pose in the map frame: position of the chassis centre on the floor, heading.
using warehouse_geometry::Pose2;

/// Velocities in the vehicle's frame.
struct Twist2
{
  double linear = 0.0;   ///< m/s forward
  double angular = 0.0;  ///< rad/s counter-clockwise
};

/// A collision that started during the steps since the last takeCollisions(): one per pair and
/// contact episode (a pair pressed together for many steps is reported once, when it starts).
struct Collision
{
  std::size_t vehicle = 0;
  bool wall = false;      ///< true: against a wall or obstacle; false: against vehicle `other`
  std::size_t other = 0;  ///< the other vehicle, if !wall (always > vehicle)
  double x = 0.0;         ///< a contact point, map frame
  double y = 0.0;
  double time = 0.0;
};

/// The closest any two vehicles' chassis have come on the floor since the start: the margin the scheduler's
/// clearances left in practice, which a contact count alone does not show.
struct Approach
{
  double gap = std::numeric_limits<double>::infinity();  ///< m between the two footprints; 0 in contact
  std::size_t vehicle = 0, other = 0;                    ///< other > vehicle
  double x = 0.0, y = 0.0;                               ///< midway between their centres, map frame
  double time = 0.0;
};

/// The lift of one vehicle.
struct LiftState
{
  bool up = false;    ///< raised, or rising
  bool busy = false;  ///< travelling
  bool loaded = false;
  std::string pallet_type;
  bool ok = true;      ///< the last command was carried out
  std::string reason;  ///< why it was refused
};

/// A lift command finished (ok) or was refused.
struct LiftResult
{
  std::size_t vehicle = 0;
  bool up = false;
  bool ok = false;
  std::string reason;
  double time = 0.0;
  std::uint64_t ref = 0;  ///< the command's, as given to lift()
};

/// A pallet's life in the world.
struct PalletEvent
{
  enum class Kind
  {
    Produced,  ///< appeared at a loading station
    Picked,    ///< attached to a lift
    Delivered  ///< handed over to a truck, which counted it
  };
  Kind kind = Kind::Produced;
  int pallet = -1;
  std::string pallet_type;
  std::string station;  ///< the loading station (Produced, Picked) or the truck (Delivered)
  std::size_t vehicle = 0;
  double time = 0.0;
};

/// A box for drawing: centre, heading, size.
struct Box
{
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  double length = 0.0, width = 0.0, height = 0.0;
};

/// A pallet, where it is.
struct PalletView
{
  int pallet = -1;
  std::string pallet_type;
  bool carried = false;
  std::size_t vehicle = 0;  ///< if carried
  Box box;
};

/// One laser scan: ranges of evenly spaced rays, counter-clockwise from angle_min.
struct Scan
{
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;  ///< range_max + 1 where a ray hits nothing (out of range)
};

/// Start poses: vehicle i at the i-th dock of the lane graph, facing along its first arc (as warehousim
/// and task_scheduler number them). More vehicles than docks are put on lane-graph intersections, in
/// node order, at least two vehicle lengths from every other start, facing along their first arc.
/// @param count 0 = one per dock
/// @throws std::invalid_argument if the graph has not enough room for count vehicles.
std::vector<Pose2> startPoses(const map_processing::LaneGraph& graph, std::size_t count,
                              double spacing = 2.0 * map_processing::kTableIVehicleLength);

class World
{
public:
  /// Builds the world: walls and obstacles of plan extruded to params.wall_height_m, a vehicle at
  /// each start pose, loading stations and trucks of graph (a pallet waits at each loading station
  /// from time 0).
  /// @throws std::invalid_argument if params are invalid.
  World(const map_processing::Floorplan& plan, const map_processing::LaneGraph& graph, const WorldParams& params,
        const std::vector<Pose2>& starts);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  std::size_t vehicleCount() const;
  static std::string vehicleName(std::size_t v) { return map_processing::vehicleName(v); }
  const WorldParams& params() const { return params_; }

  /// Wheel motor targets in rad/s (positive drives forward), clamped to +-max_wheel_speed.
  void setWheelSpeeds(std::size_t v, double left, double right);
  /// A body twist, turned into wheel speeds; when a wheel would exceed max_wheel_speed both are
  /// scaled down together, so the curvature is kept.
  void setTwist(std::size_t v, Twist2 twist);
  /// Starts raising (up) or lowering the lift; the result comes lift_time_s later (takeLiftResults).
  /// Raising picks the pallet under the vehicle (within lift_tolerance_m), lowering hands a carried
  /// pallet to the truck within truck_tolerance_m; otherwise the command is refused and the lift
  /// stays as it was. A command while the lift travels is refused at once. ref comes back in the result.
  void lift(std::size_t v, bool up, std::uint64_t ref = 0);

  /// Advances time by dt (in steps of at most params.step_s).
  void step(double dt);
  double time() const { return time_; }

  Pose2 truePose(std::size_t v) const;
  Twist2 trueTwist(std::size_t v) const;
  /// Integrated from the wheel joints' angle rates since the start, in the odometry frame (the
  /// start pose is the origin): drifts with wheel slip like a real vehicle's.
  Pose2 odomPose(std::size_t v) const;
  Twist2 odomTwist(std::size_t v) const;
  const LiftState& liftState(std::size_t v) const;
  /// One scan from the chassis centre at laser height against walls, obstacles and other vehicles.
  Scan scan(std::size_t v) const;

  std::vector<Collision> takeCollisions();
  const Approach& closestApproach() const;
  std::vector<LiftResult> takeLiftResults();
  std::vector<PalletEvent> takePalletEvents();
  /// Every pallet the trucks have counted, in order.
  /// Each pallet a truck counted (warehouse_model's Delivery, as warehousim records them).
  const std::vector<warehouse_model::Delivery>& deliveries() const;
  /// Contacts of a vehicle's chassis or carried pallet with walls or other vehicles in the last step.
  bool inContact(std::size_t v) const;

  /// For drawing: the static boxes, the vehicles' chassis, the pallets.
  const std::vector<Box>& walls() const { return wall_boxes_; }
  Box chassis(std::size_t v) const;
  std::vector<PalletView> pallets() const;

private:
  struct Impl;
  WorldParams params_;
  std::unique_ptr<Impl> impl_;
  std::vector<Box> wall_boxes_;
  double time_ = 0.0;
};

}  // namespace ode_simulator
