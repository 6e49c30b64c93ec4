#pragma once
/// The controller's names for the plane every package shares (warehouse_geometry): the map, odom and body
/// frames' poses, points on a path, the angle wrap.
#include <warehouse_geometry/planar.h>

namespace agv_controller
{
using warehouse_geometry::between;
using warehouse_geometry::compose;
using warehouse_geometry::inverse;
using warehouse_geometry::Point2;
using warehouse_geometry::Pose2;
using warehouse_geometry::wrapAngle;

}  // namespace agv_controller
