#pragma once
/// Parameters of ode_simulator's physics world, with their defaults (config/default.yaml mirrors them).
#include <map_processing/fleet.h>
#include <warehouse_params/fields.h>

#include <string>

namespace ode_simulator
{
struct WorldParams
{
  double step_s = 0.005;            ///< fixed physics step
  double real_time_factor = 0.0;    ///< 1 = wall-clock pace, 0 = as fast as possible (the node's pacing)
  double chassis_mass_kg = 150.0;   ///< Table I
  double wheel_radius_m = 0.1;      ///< Table I
  double max_wheel_speed = 20.0;    ///< rad/s, Table I
  double wheel_torque_nm = 40.0;    ///< motor torque limit
  double pallet_mass_kg = 50.0;     ///< mass of a loaded pallet
  double production_delay_s = 5.0;  ///< a new pallet appears this long after the last is taken
  bool laser = true;                ///< simulate laser scans
  double pose_fix_rate_hz = 2.0;    ///< absolute pose fix rate
  double pose_fix_noise_m = 0.02;   ///< pose fix standard deviation

  // Added with the world (world.cpp); the defaults suit the Table I vehicle.
  double chassis_length_m = map_processing::kTableIVehicleLength;
  double chassis_width_m = map_processing::kTableIVehicleWidth;
  double chassis_height_m = 0.406;    ///< Table I
  double wheel_track_m = 0.46;        ///< distance between the two driven wheels
  double wheel_friction = 0.9;        ///< Coulomb friction of a wheel on the floor (contact normal force times this)
  double lift_time_s = 2.0;           ///< a lift raises or lowers in this time
  double lift_tolerance_m = 0.25;     ///< a lift attaches a pallet whose centre is this close to the vehicle's
  double truck_tolerance_m = 0.5;     ///< a pallet is handed over when the vehicle is this close to a truck
  double pallet_length_m = 1.2;       ///< along the vehicle: a EUR pallet, 1.2 x 0.8 m
  double pallet_width_m = 0.8;        ///< across the vehicle
  double wall_height_m = 2.0;         ///< walls and obstacles are extruded to this height
  int laser_beams = 91;               ///< rays per scan, evenly over laser_fov_rad
  double laser_fov_rad = 4.71238898;  ///< 270 degrees
  double laser_range_m = 8.0;         ///< rays end here
  double laser_rate_hz = 10.0;        ///< scans per second of simulated time
  double pose_fix_noise_rad = 0.01;   ///< pose fix heading standard deviation
  double odom_rate_hz = 50.0;         ///< odometry, tf and ground truth rate
  double cmd_vel_timeout_s = 0.5;     ///< a vehicle without a cmd_vel for this long (simulated time) stops
  int seed = 1;                       ///< pose fix noise
  int solver_iterations =
    20;  ///< dWorldQuickStep iterations (10 is faster but lets the wheels creep: odometry drifts more)

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, WorldParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("step_s", p.step_s);
  visit("real_time_factor", p.real_time_factor);
  visit("chassis_mass_kg", p.chassis_mass_kg);
  visit("wheel_radius_m", p.wheel_radius_m);
  visit("max_wheel_speed", p.max_wheel_speed);
  visit("wheel_torque_nm", p.wheel_torque_nm);
  visit("pallet_mass_kg", p.pallet_mass_kg);
  visit("production_delay_s", p.production_delay_s);
  visit("laser", p.laser);
  visit("pose_fix_rate_hz", p.pose_fix_rate_hz);
  visit("pose_fix_noise_m", p.pose_fix_noise_m);
  visit("chassis_length_m", p.chassis_length_m);
  visit("chassis_width_m", p.chassis_width_m);
  visit("chassis_height_m", p.chassis_height_m);
  visit("wheel_track_m", p.wheel_track_m);
  visit("wheel_friction", p.wheel_friction);
  visit("lift_time_s", p.lift_time_s);
  visit("lift_tolerance_m", p.lift_tolerance_m);
  visit("truck_tolerance_m", p.truck_tolerance_m);
  visit("pallet_length_m", p.pallet_length_m);
  visit("pallet_width_m", p.pallet_width_m);
  visit("wall_height_m", p.wall_height_m);
  visit("laser_beams", p.laser_beams);
  visit("laser_fov_rad", p.laser_fov_rad);
  visit("laser_range_m", p.laser_range_m);
  visit("laser_rate_hz", p.laser_rate_hz);
  visit("pose_fix_noise_rad", p.pose_fix_noise_rad);
  visit("odom_rate_hz", p.odom_rate_hz);
  visit("cmd_vel_timeout_s", p.cmd_vel_timeout_s);
  visit("seed", p.seed);
  visit("solver_iterations", p.solver_iterations);
}

}  // namespace ode_simulator
