#pragma once
/// Vehicle footprints as oriented rectangles, and their overlap (separating axis test).
#include <map_processing/fleet.h>
#include <map_processing/geometry.h>

namespace warehousim
{
struct Footprint
{
  map_processing::Pose2 pose;  ///< yaw: the heading of the vehicle's length axis
  double length = map_processing::kTableIVehicleLength;
  double width = map_processing::kTableIVehicleWidth;
};

/// No point of the footprint is farther than this from its centre (half its length plus half its width, which is
/// more than half its diagonal, without a square root).
double reach(const Footprint& f);

/// True if the two rectangles share interior points (touching edges do not count).
bool overlap(const Footprint& a, const Footprint& b);

}  // namespace warehousim
