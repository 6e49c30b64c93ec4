#pragma once
/// The floor a vehicle's footprint covers while it stands, turns in place or drives along a lane, as
/// oriented rectangles grown by a pad (a disk is a rectangle of no size with the radius as pad), and
/// the distance between two such shapes. The conflict zones of the resource model are made of these.
#include <vector>

#include "map_processing/geometry.h"
#include "map_processing/rectangle.h"

namespace task_scheduler
{
/// An oriented rectangle (map_processing's) grown by pad: every point within pad of it.
struct Shape : map_processing::Rectangle
{
  double pad = 0.0;
};

/// Axis-aligned bounds of a shape, pad included.
struct Bounds
{
  double min_x, min_y, max_x, max_y;
};
Bounds bounds(const Shape& shape);

/// Distance between two shapes, 0 if they touch or overlap; exact up to 1 m (beyond, some value above 1 m).
double shapeDistance(const Shape& a, const Shape& b);

/// The footprint of a vehicle of length x width standing at p with heading (radians).
Shape footprintAt(map_processing::Point2 p, double heading, double length, double width);

/// What a vehicle covers driving straight from a to b, heading along the segment: its footprint
/// stretched by the segment.
Shape travelShape(map_processing::Point2 a, map_processing::Point2 b, double length, double width);

/// What a vehicle covers turning in place at p from heading `from` to heading `to` the short way (as
/// the simulators turn; half a turn or nearly, either way: the whole disk of its half-diagonal).
/// Footprints every few degrees, each padded by the most a corner moves between them.
std::vector<Shape> turnShapes(map_processing::Point2 p, double from, double to, double length, double width);

/// Heading of the vector d, radians.
double headingOf(map_processing::Point2 d);

/// Smallest signed angle from a to b, in (-pi, pi].
inline double angleBetween(double a, double b)
{
  return map_processing::wrapAngle(b - a);
}

}  // namespace task_scheduler
