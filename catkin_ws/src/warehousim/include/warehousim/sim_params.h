#pragma once
/// Parameters of warehousim, with their defaults (config/default.yaml mirrors them).
#include <map_processing/fleet.h>
#include <warehouse_model/timing_model.h>
#include <warehouse_params/fields.h>
#include <warehouse_params/flat_yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace warehousim
{
struct SimParams
{
  double speed = 0.5;                 ///< m/s nominal vehicle speed
  double yaw_rate = 1.0;              ///< rad/s turning in place
  double lift_up_s = 2.0;             ///< s to lift a pallet
  double lift_down_s = 2.0;           ///< s to lower a pallet
  double production_delay_s = 5.0;    ///< a new pallet appears this long after the last is taken
  double deadlock_timeout_s = 120.0;  ///< virtual s with missions pending and nobody moving
  int seed = 1;                       ///< random seed
  double step_s = 0.05;               ///< fixed virtual time step
  double vehicle_length = map_processing::kTableIVehicleLength;  ///< m: footprint for the collision monitor
  double vehicle_width = map_processing::kTableIVehicleWidth;    ///< m
  /// m: the load a vehicle carries, centred with its length along the vehicle's (1.2 x 0.8: a EUR pallet); 0 = none.
  /// A loaded vehicle's footprint is the larger of the two (the monitor and the bumper use it); the lanes are
  /// built for it too (map_processing's load_length and load_width).
  double load_length = 0.0;
  double load_width = 0.0;
  double following_gap = 0.3;    ///< m a vehicle keeps to the one ahead (its bumper sensor)
  double turn_threshold = 0.05;  ///< rad of heading error above which it turns in place
  // How a physical vehicle gets up to speed and round corners (agv_controller's limits). The defaults (0) keep the
  // paper's discrete model: full speed at once, every bend above turn_threshold turned in place at yaw_rate.
  // config/ode_calibrated.yaml sets them as the ODE runs measure them (tools/calibrate.py).
  double accel = 0.0;            ///< m/s^2 to speed up and to brake for a stop (0: at once)
  double yaw_accel = 0.0;        ///< rad/s^2 to start and stop a turn in place (0: at once)
  double bend_angle = 0.0;       ///< rad: bends sharper than this (up to turn_threshold) are driven at bend_speed
  double bend_speed = 0.0;       ///< m/s at the corner of such a bend (0: no slowing)
  double approach_speed = 0.05;  ///< m/s, the least speed while braking for a stop (with accel > 0)
  /// Vehicles that drive slower or stop for a while (vehicle_faults.h): "agv_2:slow=0.5,agv_3:pause=150+100".
  std::string faults;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
  /// The timing the lower bounds assume: speed, yaw_rate, lift and production times.
  warehouse_model::TimingModel timing() const;
  /// How these vehicles move, as the control side's lane graph carries it (LaneGraph::motion).
  map_processing::VehicleMotion motion() const;
};

/// Every field of SimParams once, by its parameter name: visit(name, field) for each, in the order of
/// config/default.yaml. The node's loader reads them all through it, and a test holds the yaml to it,
/// so that a field cannot be in one and missing from the other.
template <typename P, typename Visit, warehouse_params::IsParams<P, SimParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("speed", p.speed);
  visit("yaw_rate", p.yaw_rate);
  visit("lift_up_s", p.lift_up_s);
  visit("lift_down_s", p.lift_down_s);
  visit("production_delay_s", p.production_delay_s);
  visit("deadlock_timeout_s", p.deadlock_timeout_s);
  visit("seed", p.seed);
  visit("step_s", p.step_s);
  visit("vehicle_length", p.vehicle_length);
  visit("vehicle_width", p.vehicle_width);
  visit("load_length", p.load_length);
  visit("load_width", p.load_width);
  visit("following_gap", p.following_gap);
  visit("turn_threshold", p.turn_threshold);
  visit("accel", p.accel);
  visit("yaw_accel", p.yaw_accel);
  visit("bend_angle", p.bend_angle);
  visit("bend_speed", p.bend_speed);
  visit("approach_speed", p.approach_speed);
  visit("faults", p.faults);
}

/// Sets every field the file names (warehouse_params::readParamsFile and setField), then validates. @throws
/// std::invalid_argument naming the file and line of the setting that failed, or the file and the field validate()
/// rejects.
void loadParamsFile(const std::string& path, SimParams& params);

/// What the MAPF solvers count and no more (warehousim --grid-comparable): no turning, lifting or production time;
/// the vehicles still drive at their speed, one cell per step, and keep their footprints apart.
void makeGridComparable(SimParams& sim);

}  // namespace warehousim
