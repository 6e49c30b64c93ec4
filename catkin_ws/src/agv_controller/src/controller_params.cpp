#include "agv_controller/controller_params.h"

namespace agv_controller
{
std::string ControllerParams::validate() const
{
  if (!(max_speed > 0.0))
    return "max_speed: must be > 0";
  if (!(max_accel > 0.0))
    return "max_accel: must be > 0";
  if (!(max_yaw_rate > 0.0))
    return "max_yaw_rate: must be > 0";
  if (!(max_yaw_accel > 0.0))
    return "max_yaw_accel: must be > 0";
  if (!(max_lateral_accel > 0.0))
    return "max_lateral_accel: must be > 0";
  if (!(turn_in_place_angle > 0.0 && turn_in_place_angle < 3.2))
    return "turn_in_place_angle: must be in (0, pi]";
  if (!(lookahead > 0.0))
    return "lookahead: must be > 0";
  if (!(bend_radius > 0.0 && bend_radius <= lookahead))
    return "bend_radius: must be in (0, lookahead]";
  if (!(approach_speed > 0.0 && approach_speed <= max_speed))
    return "approach_speed: must be in (0, max_speed]";
  if (!(min_yaw_rate > 0.0 && min_yaw_rate <= max_yaw_rate))
    return "min_yaw_rate: must be in (0, max_yaw_rate]";
  if (!(position_tolerance > 0.0))
    return "position_tolerance: must be > 0";
  if (!(heading_tolerance > 0.0))
    return "heading_tolerance: must be > 0";
  if (!(coarse_position_tolerance >= position_tolerance))
    return "coarse_position_tolerance: must be >= position_tolerance";
  if (max_reposition_attempts < 0)
    return "max_reposition_attempts: must be >= 0";
  if (!(odom_trans_noise >= 0.0))
    return "odom_trans_noise: must be >= 0";
  if (!(odom_rot_noise >= 0.0))
    return "odom_rot_noise: must be >= 0";
  if (!(odom_rot_per_m_noise >= 0.0))
    return "odom_rot_per_m_noise: must be >= 0";
  if (!(min_fix_sigma > 0.0))
    return "min_fix_sigma: must be > 0";
  if (!(fix_gate >= 0.0))
    return "fix_gate: must be >= 0 (0: no gate)";
  if (fix_gate_max_rejects < 0)
    return "fix_gate_max_rejects: must be >= 0";
  if (fix_agree_count < 0 || fix_agree_count == 1)
    return "fix_agree_count: must be 0 (off) or >= 2 (one outlier agrees only with itself)";
  if (fix_doubt_hold < 0)
    return "fix_doubt_hold: must be >= 0 (0: off)";
  if (!(unknown_fix_sigma >= min_fix_sigma))
    return "unknown_fix_sigma: must be >= min_fix_sigma";
  if (!(odom_timeout_s > 0.0))
    return "odom_timeout_s: must be > 0";
  if (!(fix_timeout_s > 0.0))
    return "fix_timeout_s: must be > 0";
  if (!(lift_timeout_s > 0.0))
    return "lift_timeout_s: must be > 0";
  if (!(control_rate_hz >= 1.0 && control_rate_hz <= 1000.0))
    return "control_rate_hz: must be in [1, 1000]";
  if (map_frame.empty())
    return "map_frame: must not be empty";
  if (map_topic.empty())
    return "map_topic: must not be empty";
  if (!(move_base_cushion_m >= 0.0 && move_base_cushion_m <= 2.0))
    return "move_base_cushion_m: must be in [0, 2]";
  return "";
}

}  // namespace agv_controller
