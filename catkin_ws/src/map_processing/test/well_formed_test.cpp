// Well-formedness: every endpoint reaches every other without passing a third.
#include <gtest/gtest.h>

#include "map_processing/well_formed.h"

namespace map_processing
{
namespace
{
/// A corridor J0 - J1 - J2 with a dock and a truck at its ends and a station hanging off J1.
LaneGraph corridorWithSpur()
{
  LaneGraph g;
  const NodeId dock = g.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const NodeId j0 = g.addNode({2, 0});
  const NodeId j1 = g.addNode({6, 0});
  const NodeId j2 = g.addNode({10, 0});
  const NodeId truck = g.addNode({12, 0}, NodeKind::Unloading, "Truck-1");
  const NodeId loading = g.addNode({6, 2}, NodeKind::Loading, "Loading-A", "A");
  g.addArc(dock, j0, {}, 1, false);
  g.addArc(j0, j1, {}, 1, false);
  g.addArc(j1, j2, {}, 1, false);
  g.addArc(j2, truck, {}, 1, false);
  g.addArc(j1, loading, {}, 1, false);
  return g;
}

TEST(WellFormedTest, StationsOnSpursAreWellFormed)
{
  const WellFormedReport report = wellFormedReport(corridorWithSpur());
  EXPECT_EQ(report.line, "well_formed=yes");
  EXPECT_TRUE(report.details.empty());
}

TEST(WellFormedTest, AStationOnTheOnlyWayIsNamed)
{
  // Dock - Loading-A - Truck in a line: the station lies between the dock and the truck.
  LaneGraph g;
  const NodeId dock = g.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const NodeId loading = g.addNode({8, 0}, NodeKind::Loading, "Loading-A", "A");
  const NodeId truck = g.addNode({16, 0}, NodeKind::Unloading, "Truck-1");
  g.addArc(dock, loading, {}, 1, false);
  g.addArc(loading, truck, {}, 1, false);
  const WellFormedReport report = wellFormedReport(g);
  EXPECT_EQ(report.line, "well_formed=no offenders=Loading-A");
  ASSERT_EQ(report.details.size(), 2u);
  EXPECT_EQ(report.details[0], "Dock-1 -> Truck-1 passes Loading-A");
  EXPECT_EQ(report.details[1], "Truck-1 -> Dock-1 passes Loading-A");
}

TEST(WellFormedTest, ADetourAroundAnEndpointKeepsItWellFormed)
{
  LaneGraph g = corridorWithSpur();
  // A dock on a lane of its own J0 - Dock-2 - J1, beside the corridor J0 - J1 that bypasses it.
  const NodeId dock2 = g.addNode({4, 0.5}, NodeKind::Dock, "Dock-2");
  g.addArc(1, dock2, {}, 1, false);
  g.addArc(dock2, 2, {}, 1, false);
  EXPECT_EQ(wellFormedReport(g).line, "well_formed=yes");
}

TEST(WellFormedTest, OneWayArcsAreFollowedInTheirDirectionOnly)
{
  // A one-way loop J -> Truck -> Loading -> J off the dock: each of the two is on the way to the other.
  LaneGraph g;
  const NodeId dock = g.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  const NodeId j = g.addNode({4, 0});
  const NodeId truck = g.addNode({8, 0}, NodeKind::Unloading, "Truck-1");
  const NodeId loading = g.addNode({4, 4}, NodeKind::Loading, "Loading-A", "A");
  g.addArc(dock, j, {}, 1, false);
  g.addArc(j, truck, {}, 1, true);
  g.addArc(truck, loading, {}, 1, true);
  g.addArc(loading, j, {}, 1, true);
  const WellFormedReport report = wellFormedReport(g);
  EXPECT_EQ(report.line, "well_formed=no offenders=Truck-1,Loading-A");
  EXPECT_EQ(report.details,
            (std::vector<std::string>{"Dock-1 -> Loading-A passes Truck-1", "Truck-1 -> Dock-1 passes Loading-A"}));
}

TEST(WellFormedTest, UnreachableEndpointsBreakIt)
{
  LaneGraph g = corridorWithSpur();
  g.addNode({30, 30}, NodeKind::Dock, "Dock-9");
  const WellFormedReport report = wellFormedReport(g);
  EXPECT_EQ(report.line, "well_formed=no offenders=none");
  ASSERT_FALSE(report.details.empty());
  EXPECT_EQ(report.details[0], "Dock-1 -> Dock-9 is unreachable");
}

TEST(WellFormedTest, EndpointsSharingAVertexAreInEachOthersWay)
{
  EndpointGraph g;
  g.next = {{1}, {0, 2}, {1}};
  g.endpoint_vertex = {0, 2, 2};  // endpoints 1 and 2 share vertex 2 (one resource)
  const WellFormedness result = checkWellFormed(g);
  EXPECT_FALSE(result.wellFormed());
  EXPECT_EQ(result.offenders, (std::vector<std::size_t>{1, 2}));
}

TEST(WellFormedTest, BadVerticesAreRejected)
{
  EndpointGraph g;
  g.next = {{3}};
  EXPECT_THROW(checkWellFormed(g), std::invalid_argument);
  g.next = {{}};
  g.endpoint_vertex = {1};
  EXPECT_THROW(checkWellFormed(g), std::invalid_argument);
}

}  // namespace
}  // namespace map_processing
