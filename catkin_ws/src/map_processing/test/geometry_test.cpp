#include "map_processing/geometry.h"
#include "map_processing/fleet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace map_processing
{
namespace
{
constexpr double kTol = 1e-12;

Polygon unitSquare()
{
  return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
}

/// L-shape: 2x2 square minus the top-right 1x1 quadrant (concave corner at (1, 1)).
Polygon lShape()
{
  return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
}

TEST(Geometry, PointOperators)
{
  const Point2 a{1, 2};
  const Point2 b{3, -1};
  EXPECT_DOUBLE_EQ((a + b).x, 4.0);
  EXPECT_DOUBLE_EQ((a - b).y, 3.0);
  EXPECT_DOUBLE_EQ((2.0 * a).y, 4.0);
  EXPECT_DOUBLE_EQ(dot(a, b), 1.0);
  EXPECT_DOUBLE_EQ(cross(a, b), -7.0);
  EXPECT_DOUBLE_EQ(norm(Point2{3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(distance(Point2{1, 1}, Point2{4, 5}), 5.0);
}

TEST(Geometry, PolylineLengthEmptyAndSinglePoint)
{
  EXPECT_DOUBLE_EQ(polylineLength({}), 0.0);
  EXPECT_DOUBLE_EQ(polylineLength({{3, 3}}), 0.0);
}

TEST(Geometry, PolylineLengthSegments)
{
  EXPECT_DOUBLE_EQ(polylineLength({{0, 0}, {3, 4}}), 5.0);
  EXPECT_DOUBLE_EQ(polylineLength({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 3.0);
  // Doubling back counts both ways; repeated points add nothing.
  EXPECT_DOUBLE_EQ(polylineLength({{0, 0}, {2, 0}, {2, 0}, {0, 0}}), 4.0);
}

TEST(Geometry, DistanceToSegmentInterior)
{
  EXPECT_NEAR(distanceToSegment({1, 2}, {0, 0}, {4, 0}), 2.0, kTol);
  EXPECT_NEAR(distanceToSegment({1, -3}, {0, 0}, {4, 0}), 3.0, kTol);
  // Diagonal segment: distance from (0, 2) to y = x is sqrt(2).
  EXPECT_NEAR(distanceToSegment({0, 2}, {-5, -5}, {5, 5}), std::sqrt(2.0), kTol);
}

TEST(Geometry, DistanceToSegmentBeyondEnds)
{
  EXPECT_NEAR(distanceToSegment({-3, 4}, {0, 0}, {4, 0}), 5.0, kTol);
  EXPECT_NEAR(distanceToSegment({7, 4}, {0, 0}, {4, 0}), 5.0, kTol);
}

TEST(Geometry, DistanceToSegmentOnSegment)
{
  EXPECT_NEAR(distanceToSegment({2, 0}, {0, 0}, {4, 0}), 0.0, kTol);
  EXPECT_NEAR(distanceToSegment({4, 0}, {0, 0}, {4, 0}), 0.0, kTol);
}

TEST(Geometry, DistanceToDegenerateSegment)
{
  EXPECT_NEAR(distanceToSegment({4, 5}, {1, 1}, {1, 1}), 5.0, kTol);
  EXPECT_NEAR(distanceToSegment({1, 1}, {1, 1}, {1, 1}), 0.0, kTol);
}

TEST(Geometry, DistanceToSegmentSymmetricInEnds)
{
  const Point2 p{0.3, 1.7};
  EXPECT_NEAR(distanceToSegment(p, {-1, 0.5}, {2, -0.5}), distanceToSegment(p, {2, -0.5}, {-1, 0.5}), kTol);
}

TEST(Geometry, InsideSquare)
{
  const Polygon sq = unitSquare();
  EXPECT_TRUE(insidePolygon({0.5, 0.5}, sq));
  EXPECT_TRUE(insidePolygon({0.01, 0.99}, sq));
  EXPECT_FALSE(insidePolygon({1.5, 0.5}, sq));
  EXPECT_FALSE(insidePolygon({-0.5, 0.5}, sq));
  EXPECT_FALSE(insidePolygon({0.5, 1.5}, sq));
  EXPECT_FALSE(insidePolygon({0.5, -0.1}, sq));
  EXPECT_FALSE(insidePolygon({2, 2}, sq));
}

TEST(Geometry, InsideSquareEitherOrientation)
{
  const Polygon cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_TRUE(insidePolygon({0.5, 0.5}, cw));
  EXPECT_FALSE(insidePolygon({1.5, 0.5}, cw));
}

TEST(Geometry, InsideConcaveLShape)
{
  const Polygon l = lShape();
  EXPECT_TRUE(insidePolygon({0.5, 0.5}, l));
  EXPECT_TRUE(insidePolygon({1.5, 0.5}, l));
  EXPECT_TRUE(insidePolygon({0.5, 1.5}, l));
  EXPECT_FALSE(insidePolygon({1.5, 1.5}, l)) << "the notch is outside";
  EXPECT_FALSE(insidePolygon({1.9, 1.9}, l));
  EXPECT_FALSE(insidePolygon({2.5, 0.5}, l));
  // A ray through the notch at the vertex height must not confuse the parity.
  EXPECT_TRUE(insidePolygon({0.5, 1.0}, l));
}

TEST(Geometry, InsideClosedListSameAsUnclosed)
{
  // Polygons are implicitly closed; an explicitly repeated first point must not change the answer.
  Polygon open = lShape();
  Polygon closed = open;
  closed.push_back(closed.front());
  for (double x = -0.25; x <= 2.25; x += 0.125)
    for (double y = -0.25; y <= 2.25; y += 0.125)
    {
      const Point2 p{x + 0.01, y + 0.013};  // keep off the boundary
      EXPECT_EQ(insidePolygon(p, open), insidePolygon(p, closed)) << x << ", " << y;
      EXPECT_NEAR(distanceToPolygonBoundary(p, open), distanceToPolygonBoundary(p, closed), kTol);
    }
}

TEST(Geometry, InsideDegeneratePolygons)
{
  EXPECT_FALSE(insidePolygon({0, 0}, {}));
  EXPECT_FALSE(insidePolygon({0, 0}, {{0, 0}}));
  EXPECT_FALSE(insidePolygon({0.5, 0}, {{0, 0}, {1, 0}}));
}

TEST(Geometry, DistanceToSquareBoundary)
{
  const Polygon sq = unitSquare();
  EXPECT_NEAR(distanceToPolygonBoundary({0.5, 0.5}, sq), 0.5, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({0.2, 0.5}, sq), 0.2, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({0.5, 0.9}, sq), 0.1, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({3, 0.5}, sq), 2.0, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({4, 5}, sq), 5.0, kTol);  // nearest is corner (1, 1)
  EXPECT_NEAR(distanceToPolygonBoundary({1, 0.3}, sq), 0.0, kTol);
}

TEST(Geometry, DistanceToSquareBoundaryUsesClosingEdge)
{
  // The left edge (0,1)-(0,0) exists only as the implied closing edge.
  EXPECT_NEAR(distanceToPolygonBoundary({-0.5, 0.5}, unitSquare()), 0.5, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({0.1, 0.5}, unitSquare()), 0.1, kTol);
}

TEST(Geometry, DistanceToLShapeBoundary)
{
  const Polygon l = lShape();
  EXPECT_NEAR(distanceToPolygonBoundary({1.5, 1.5}, l), 0.5, kTol);              // in the notch
  EXPECT_NEAR(distanceToPolygonBoundary({0.9, 0.9}, l), std::sqrt(0.02), kTol);  // nearest is the concave corner
  EXPECT_NEAR(distanceToPolygonBoundary({0.5, 0.5}, l), 0.5, kTol);
}

TEST(Geometry, DistanceToDegeneratePolygons)
{
  EXPECT_EQ(distanceToPolygonBoundary({0, 0}, {}), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(distanceToPolygonBoundary({3, 4}, {{0, 0}}), 5.0, kTol);
  EXPECT_NEAR(distanceToPolygonBoundary({0.5, 2}, {{0, 0}, {1, 0}}), 2.0, kTol);
}

// The vehicles' names both ways: what the scheduler calls agv_3 is the simulators' vehicle 2.
TEST(Fleet, VehicleIndexInvertsVehicleName)
{
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_EQ(vehicleIndex(vehicleName(i), 12), i);
  EXPECT_EQ(vehicleIndex("agv_12", 11), std::nullopt);
  for (const char* nobody : {"agv_0", "agv_01", "agv_", "agv_x", "AGV_1", "agv_1 ", "agv_-1", "agv_99999999999"})
    EXPECT_EQ(vehicleIndex(nobody, 12), std::nullopt) << nobody;
}

}  // namespace
}  // namespace map_processing
