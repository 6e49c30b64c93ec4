#pragma once
/// Parameters of agv_controller, with their defaults (config/default.yaml mirrors them).
#include <warehouse_params/fields.h>

#include <string>

namespace agv_controller
{
struct ControllerParams
{
  // Path following.
  double max_speed = 0.5;            ///< m/s
  double max_accel = 0.5;            ///< m/s^2
  double max_yaw_rate = 1.0;         ///< rad/s
  double max_yaw_accel = 2.0;        ///< rad/s^2, turning in place
  double max_lateral_accel = 0.25;   ///< m/s^2: speed on curves is sqrt(this / curvature)
  double turn_in_place_angle = 0.6;  ///< rad of heading error above which the vehicle turns in place
  double lookahead = 0.4;            ///< m, pure-pursuit look-ahead distance
  /// m: a bend of more than 0.15 rad driven through is turned on about this radius at its corner (the look-ahead
  /// shrinks to it there, the speed to max_yaw_rate times it), as close as a moving vehicle comes to the turn in
  /// place the task scheduler reserves the floor for
  double bend_radius = 0.2;
  double approach_speed = 0.05;  ///< m/s, the least speed while closing in on a stop
  double min_yaw_rate = 0.05;    ///< rad/s, the least turn rate while aligning
  // Stopping.
  double position_tolerance = 0.03;         ///< m, station stop (precise)
  double heading_tolerance = 0.05;          ///< rad, station stop and final heading
  double coarse_position_tolerance = 0.15;  ///< m, end of a path that is not a station
  int max_reposition_attempts = 3;          ///< corrections after a station stop missed the tolerance
  // Localisation (EKF).
  double odom_trans_noise = 0.001;      ///< m^2 of position variance added per metre driven
  double odom_rot_noise = 0.002;        ///< rad^2 of yaw variance added per radian turned
  double odom_rot_per_m_noise = 0.001;  ///< rad^2 of yaw variance added per metre driven
  double unknown_fix_sigma = 0.05;      ///< m and rad: for fixes whose covariance says 0 (unknown)
  double fix_gate = 16.27;              ///< squared Mahalanobis distance beyond which a fix is an outlier; 0: none
  int fix_gate_max_rejects = 10;        ///< outliers in a row after which the next fix re-localises
  int fix_agree_count = 3;              ///< outliers in a row that agree with each other re-localise; 0: off
  int fix_doubt_hold = 2;               ///< outliers in a row that stop a path being followed until one fuses; 0: off
  double min_fix_sigma = 0.005;         ///< m and rad: fixes claiming less are taken as this
  // Watchdogs and the node.
  double odom_timeout_s = 0.5;    ///< no odometry for this long: a path being followed fails ("lost")
  double fix_timeout_s = 10.0;    ///< no pose fix for this long: a path being followed fails ("lost")
  double lift_timeout_s = 30.0;   ///< a lift command unanswered for this long fails
  double control_rate_hz = 30.0;  ///< control loop (ROS time)
  std::string map_frame = "map";  ///< the frame of paths, pose fixes and the tf parent of odom
  /// nav_msgs/OccupancyGrid (map_processing's, latched) move_base plans its goals on
  std::string map_topic = "/map";
  /// m move_base's paths keep beyond the map's margin where there is room (planOnGrid)
  double move_base_cushion_m = 0.15;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, ControllerParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("max_speed", p.max_speed);
  visit("max_accel", p.max_accel);
  visit("max_yaw_rate", p.max_yaw_rate);
  visit("max_yaw_accel", p.max_yaw_accel);
  visit("max_lateral_accel", p.max_lateral_accel);
  visit("turn_in_place_angle", p.turn_in_place_angle);
  visit("lookahead", p.lookahead);
  visit("bend_radius", p.bend_radius);
  visit("approach_speed", p.approach_speed);
  visit("min_yaw_rate", p.min_yaw_rate);
  visit("position_tolerance", p.position_tolerance);
  visit("heading_tolerance", p.heading_tolerance);
  visit("coarse_position_tolerance", p.coarse_position_tolerance);
  visit("max_reposition_attempts", p.max_reposition_attempts);
  visit("odom_trans_noise", p.odom_trans_noise);
  visit("odom_rot_noise", p.odom_rot_noise);
  visit("odom_rot_per_m_noise", p.odom_rot_per_m_noise);
  visit("min_fix_sigma", p.min_fix_sigma);
  visit("unknown_fix_sigma", p.unknown_fix_sigma);
  visit("fix_gate", p.fix_gate);
  visit("fix_gate_max_rejects", p.fix_gate_max_rejects);
  visit("fix_agree_count", p.fix_agree_count);
  visit("fix_doubt_hold", p.fix_doubt_hold);
  visit("odom_timeout_s", p.odom_timeout_s);
  visit("fix_timeout_s", p.fix_timeout_s);
  visit("lift_timeout_s", p.lift_timeout_s);
  visit("control_rate_hz", p.control_rate_hz);
  visit("map_frame", p.map_frame);
  visit("map_topic", p.map_topic);
  visit("move_base_cushion_m", p.move_base_cushion_m);
}

}  // namespace agv_controller
