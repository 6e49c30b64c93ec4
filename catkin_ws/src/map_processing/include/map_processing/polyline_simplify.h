#pragma once
/// Douglas-Peucker simplification that keeps a lane's clearance.
#include "map_processing/clearance_grid.h"
#include "map_processing/geometry.h"

namespace map_processing
{
/// Douglas-Peucker with tolerance, except that a simplified segment is also split (at its
/// farthest point) while grid.segmentClear(segment, clearance) fails, so the result keeps the
/// clearance wherever the input does between consecutive points. Endpoints are kept exactly;
/// consecutive duplicate points are dropped.
Polyline simplifyPolyline(const Polyline& line, double tolerance, const ClearanceGrid& grid, double clearance);

/// Drops the vertices within radius of either end where the end sees the next vertex beyond them
/// with clearance. Skeleton chains wander inside a junction's cell cluster before they leave it;
/// left alone, two chains leaving one junction can cross each other right beside it.
Polyline straightenEnds(const Polyline& line, double radius, const ClearanceGrid& grid, double clearance);

}  // namespace map_processing
