#pragma once
/// Parameters of agv_controller, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace agv_controller
{
struct ControllerParams
{
  double max_speed = 0.5;            ///< m/s
  double max_accel = 0.5;            ///< m/s^2
  double max_yaw_rate = 1.0;         ///< rad/s
  double turn_in_place_angle = 0.6;  ///< rad of heading error above which the vehicle turns in place
  double lookahead = 0.4;            ///< m, pure-pursuit look-ahead distance
  double position_tolerance = 0.03;  ///< m, station stop
  double heading_tolerance = 0.05;   ///< rad, station stop

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace agv_controller
