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
  if (!(turn_in_place_angle > 0.0 && turn_in_place_angle < 3.2))
    return "turn_in_place_angle: must be in (0, pi]";
  if (!(lookahead > 0.0))
    return "lookahead: must be > 0";
  if (!(position_tolerance > 0.0))
    return "position_tolerance: must be > 0";
  if (!(heading_tolerance > 0.0))
    return "heading_tolerance: must be > 0";
  return "";
}

}  // namespace agv_controller
