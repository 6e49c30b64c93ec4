#pragma once
/// Plain 2-D geometry shared by the floorplan reader, the lane graph and its users.
#include <warehouse_geometry/planar.h>

#include <cmath>
#include <vector>

namespace map_processing
{
// The plane's types and operations are warehouse_geometry's, brought into this namespace: one Point2 for the
// map pipeline, its users and the on-vehicle controller.
using warehouse_geometry::cross;
using warehouse_geometry::distance;
using warehouse_geometry::dot;
using warehouse_geometry::norm;
using warehouse_geometry::Point2;
using warehouse_geometry::Pose2;
using warehouse_geometry::poseAt;
using warehouse_geometry::wrapAngle;

/// Open chain of points.
using Polyline = std::vector<Point2>;
/// Simple polygon; the closing edge back to the first point is implied.
using Polygon = std::vector<Point2>;

/// Length of a polyline.
double polylineLength(const Polyline& line);
/// Shortest distance from p to segment [a, b].
double distanceToSegment(Point2 p, Point2 a, Point2 b);
/// Whether segments [a, b] and [c, d] cross at a point inside both (touching at an end does not count,
/// nor do parallel segments).
bool segmentsCross(Point2 a, Point2 b, Point2 c, Point2 d);
/// Shortest distance from p to a polyline (its first point if it has one only).
double distanceToPolyline(Point2 p, const Polyline& line);
/// Even-odd point-in-polygon test (points on the boundary may go either way).
bool insidePolygon(Point2 p, const Polygon& polygon);
/// Shortest distance from p to the boundary of a polygon.
double distanceToPolygonBoundary(Point2 p, const Polygon& polygon);

}  // namespace map_processing
