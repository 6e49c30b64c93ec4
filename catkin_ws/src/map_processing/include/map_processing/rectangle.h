#pragma once
/// Oriented rectangles (a vehicle's footprint, its load, the floor a move sweeps): their corners, the
/// distance between two, and whether two overlap. One copy for the scheduler's conflict zones,
/// warehousim's monitor and bumper, and the ODE world's closest approach.
#include <array>

#include "map_processing/geometry.h"

namespace map_processing
{
struct Rectangle
{
  Point2 centre;
  Point2 axis{1.0, 0.0};  ///< unit vector along the half_length side
  double half_length = 0.0;
  double half_width = 0.0;
};

/// A length x width rectangle centred at centre, its length along heading (rad).
Rectangle rectangleAt(Point2 centre, double heading, double length, double width);
/// Front left, front right, rear right, rear left (front: along axis; left: axis turned counter-clockwise).
std::array<Point2, 4> corners(const Rectangle& r);
/// Least distance between the two rectangles; 0 where they overlap or touch.
double rectangleGap(const Rectangle& a, const Rectangle& b);
/// Whether the two share interior points (touching edges, and overlaps within 1e-9 m, do not count).
bool rectanglesOverlap(const Rectangle& a, const Rectangle& b);

}  // namespace map_processing
