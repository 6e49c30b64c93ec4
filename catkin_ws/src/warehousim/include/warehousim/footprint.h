#pragma once
/// Vehicle footprints as oriented rectangles, and their overlap (separating axis test).
#include <map_processing/fleet.h>
#include <map_processing/geometry.h>

namespace warehousim
{
struct Pose
{
  map_processing::Point2 position;
  double yaw = 0.0;  ///< rad, heading of the vehicle's length axis
};

struct Footprint
{
  Pose pose;
  double length = map_processing::kTableIVehicleLength;
  double width = map_processing::kTableIVehicleWidth;
};

/// True if the two rectangles share interior points (touching edges do not count).
bool overlap(const Footprint& a, const Footprint& b);

}  // namespace warehousim
