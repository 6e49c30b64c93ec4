// Footprint shapes, and the resources and holds worked out from them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "task_scheduler/conflict_zones.h"
#include "task_scheduler/footprint_shapes.h"
#include "task_scheduler/resource_well_formed.h"
#include "task_scheduler/route_geometry.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using map_processing::NodeId;
using map_processing::Point2;
using testing::GraphBuilder;

constexpr double kLength = 0.762, kWidth = 0.635;

TEST(FootprintShapesTest, DistancesBetweenFootprints)
{
  const Shape a = footprintAt({0, 0}, 0.0, kLength, kWidth);
  // Side by side, 1.1 m apart: 1.1 - 0.635 between them.
  EXPECT_NEAR(shapeDistance(a, footprintAt({0, 1.1}, 0.0, kLength, kWidth)), 1.1 - kWidth, 1e-9);
  // In line, nose to tail.
  EXPECT_NEAR(shapeDistance(a, footprintAt({1.5, 0}, M_PI, kLength, kWidth)), 1.5 - kLength, 1e-9);
  // Perpendicular, corner to side: a dock 0.8 m off a lane.
  EXPECT_NEAR(shapeDistance(a, footprintAt({0, 0.8}, M_PI / 2, kLength, kWidth)), 0.8 - 0.381 - 0.3175, 1e-9);
  EXPECT_EQ(shapeDistance(a, footprintAt({0.5, 0.2}, 0.7, kLength, kWidth)), 0.0);
  // A disk (turning vehicle) against a footprint.
  const Shape disk{{{0, 1.2}, {1, 0}, 0, 0}, 0.5};
  EXPECT_NEAR(shapeDistance(a, disk), 1.2 - 0.3175 - 0.5, 1e-9);
  // Driving along a segment covers the footprint stretched by it.
  const Shape along = travelShape({0, 0}, {3, 0}, kLength, kWidth);
  EXPECT_NEAR(shapeDistance(along, footprintAt({4, 0}, 0.0, kLength, kWidth)), 1 - kLength, 1e-9);
}

TEST(FootprintShapesTest, TurnShapesCoverEveryHeadingBetween)
{
  const std::vector<Shape> turn = turnShapes({0, 0}, 0.0, M_PI / 2, kLength, kWidth);
  ASSERT_GT(turn.size(), 2u);
  for (double heading = 0.0; heading <= M_PI / 2; heading += 0.013)
  {
    const Point2 along{std::cos(heading), std::sin(heading)}, across{-along.y, along.x};
    for (double u : {-1.0, 1.0})
      for (double v : {-1.0, 1.0})
      {
        const Point2 corner = (0.5 * kLength * u) * along + (0.5 * kWidth * v) * across;
        const Shape point{{corner, {1, 0}, 0, 0}, 0};
        double nearest = 1e9;
        for (const Shape& s : turn)
          nearest = std::min(nearest, shapeDistance(s, point));
        EXPECT_EQ(nearest, 0.0) << "heading " << heading;
      }
  }
  // Half a turn, or nearly: the whole disk.
  const std::vector<Shape> back = turnShapes({1, 1}, 0.0, M_PI, kLength, kWidth);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back.front().pad, 0.5 * std::hypot(kLength, kWidth), 1e-12);
}

/// The resource of a node.
const Resource& resourceOf(const PhysicalModel& physical, NodeId node)
{
  return physical.model->resource(physical.model->nodeResource(node));
}

/// Checks a row of docks made by testing::dockRowLayout: each dock and its spur one resource, no dock
/// sharing with a junction, no turning back beside them, well-formed.
void expectDocksOnTheirOwn(const GraphBuilder& b, const PhysicalModel& physical, int docks)
{
  EXPECT_TRUE(physical.cramped.empty()) << physical.cramped.front().text;
  for (int k = 1; k <= docks; ++k)
  {
    const NodeId dock = b.id("D" + std::to_string(k)), junction = b.id("J" + std::to_string(k));
    const Resource& own = resourceOf(physical, dock);
    EXPECT_EQ(own.nodes, std::vector<NodeId>{dock}) << "D" << k;
    // The spur, too short to stop on, is the dock's.
    ASSERT_EQ(own.arcs.size(), 1u);
    EXPECT_EQ(physical.model->arcResource(own.arcs.front()), own.id);
    for (NodeId n : resourceOf(physical, junction).nodes)
      EXPECT_EQ(b.graph().node(n).kind, map_processing::NodeKind::Intersection) << "J" << k;
    // Turning back at the junction would sweep the parked vehicle.
    EXPECT_FALSE(physical.mayTurnBack(junction)) << "J" << k;
    EXPECT_TRUE(physical.mayTurnBack(dock));
  }
  EXPECT_TRUE(wellFormed(*physical.model).well_formed) << wellFormed(*physical.model).line;
}

TEST(ConflictZonesTest, DocksOnShortSpursInARowAreEachTheirOwnResource)
{
  // Six docks 2 m apart, 0.8 m spurs: parked side by side next to the lane with a hand's breadth to spare.
  const GraphBuilder b = testing::dockRowLayout(6, 2.0, 0.8);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  expectDocksOnTheirOwn(b, physical, 6);
  // No vehicle can wait between two junctions 2 m apart clear of the bumper of one entering either: the
  // junctions are one resource, their docks not.
  EXPECT_EQ(resourceOf(physical, b.id("J1")).nodes.size(), 6u);
}

TEST(ConflictZonesTest, DocksFartherApartLeaveRoomToWaitBetweenTheirJunctions)
{
  const GraphBuilder b = testing::dockRowLayout(4, 2.2, 0.8);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  expectDocksOnTheirOwn(b, physical, 4);
  for (int k = 1; k <= 4; ++k)
    EXPECT_EQ(resourceOf(physical, b.id("J" + std::to_string(k))).nodes.size(), 1u) << "J" << k;
  const map_processing::ArcId between = 2;  // J1-J2 (arcs: W-J1, J1-D1, J1-J2, ...)
  ASSERT_EQ(b.graph().arc(between).from, b.id("J1"));
  EXPECT_TRUE(physical.model->isArc(physical.model->arcResource(between)));
  EXPECT_FALSE(physical.holds->tooShort(between));
}

TEST(ConflictZonesTest, ADockTooCloseToItsLaneSharesItsJunctionAndSaysByHowMuch)
{
  const GraphBuilder b = testing::dockRowLayout(3, 2.0, 0.6);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  ASSERT_EQ(physical.cramped.size(), 3u);
  for (const CrampedEndpoint& c : physical.cramped)
  {
    EXPECT_EQ(physical.model->nodeResource(c.endpoint), physical.model->nodeResource(c.with)) << c.text;
    // Parked beside a vehicle passing on the lane, it needs half its length, half a width and the clearance.
    EXPECT_NEAR(c.missing_m, 0.381 + 0.3175 + 0.1 - 0.6, 0.02) << c.text;
    EXPECT_NE(c.text.find("short of room"), std::string::npos) << c.text;
  }
  const ResourceWellFormedness result = wellFormed(*physical.model);
  EXPECT_FALSE(result.well_formed);
  EXPECT_FALSE(result.offenders.empty()) << result.line;
}

TEST(ConflictZonesTest, ParallelLanesAMetreApartStaySeparate)
{
  // Two one-way lanes 1.1 m apart (a wide aisle's two directions), joined at their ends by crossovers.
  GraphBuilder b;
  b.node("a0", 0, 0);
  b.node("a1", 12, 0);
  b.node("b0", 0, 1.1);
  b.node("b1", 12, 1.1);
  b.arc("a0", "a1", 8, true);
  b.arc("b1", "b0", 8, true);
  b.arc("a1", "b1", 1, true);
  b.arc("b0", "a0", 1, true);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  EXPECT_NE(physical.model->arcResource(0), physical.model->arcResource(1));
  EXPECT_TRUE(physical.model->isArc(physical.model->arcResource(0)));
  EXPECT_TRUE(physical.model->isArc(physical.model->arcResource(1)));
  // Vehicles queue on both lanes side by side.
  EXPECT_GE(physical.holds->slots(0), 5u);
  EXPECT_GE(physical.holds->slots(1), 5u);
}

TEST(ConflictZonesTest, AWideAislesTwoLanesMeetingAtBothEndsStaySeparateArcs)
{
  // map_processing's two one-way lanes of a 24 m aisle: both leave the junctions at 30 degrees and run 1.1 m apart.
  // They meet at both ends, so where they come close says which end's hold must grow: not the long middle
  // segment's centre, which is as near one end as the other (growing the far end took the whole arc, and the
  // aisle became one cluster).
  GraphBuilder b;
  b.node("w0", -4, 0);
  b.node("w", 0, 0);
  b.node("e", 24, 0);
  b.node("e0", 28, 0);
  b.arc("w0", "w", 4);
  b.arc("e", "e0", 4);
  const map_processing::ArcId east = b.polyArc("w", "e", {{0.95, -0.55}, {23.05, -0.55}}, 16, true);
  const map_processing::ArcId west = b.polyArc("e", "w", {{23.05, 0.55}, {0.95, 0.55}}, 16, true);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  const ResourceModel& model = *physical.model;
  EXPECT_TRUE(model.isArc(model.arcResource(east)));
  EXPECT_TRUE(model.isArc(model.arcResource(west)));
  EXPECT_NE(model.arcResource(east), model.arcResource(west));
  EXPECT_NE(model.nodeResource(b.id("w")), model.nodeResource(b.id("e")));
  // Vehicles queue on both lanes side by side, over most of the aisle.
  EXPECT_GE(physical.holds->slots(east), 14u);
  EXPECT_GE(physical.holds->slots(west), 14u);
}

TEST(ConflictZonesTest, AVehicleWaitingAtAHoldKeepsTheTrackingAllowanceFromOneDrivingOut)
{
  // vmac2011's trucks' corridor (arcs 26 and 27, nodes 19 and 20): two one-way lanes that change lane out of each
  // junction at 30 degrees. In ODE S1 a vehicle stopped at the west lane's hold before node 19 was touched by one
  // driving out of node 19 on the east lane: the holds kept 0.098 m between their nominal footprints, and the
  // driving vehicle's controller strays that far in the lane change. The hold must keep the clearance plus the
  // tracking allowance from every pose of a vehicle leaving the node until it is clear of it.
  GraphBuilder b;
  b.node("w0", 30.125, 15.275);
  b.node("w", 36.125, 15.275);
  b.node("e", 42.125, 15.275);
  b.node("e0", 48.125, 15.275);
  b.arc("w0", "w", 6);
  b.arc("e", "e0", 6);
  const map_processing::ArcId east =
    b.polyArc("w", "e", {{36.887, 15.275}, {37.833, 14.729}, {40.417, 14.729}, {41.363, 15.275}}, 2, true);
  const map_processing::ArcId west =
    b.polyArc("e", "w", {{41.363, 15.275}, {40.625, 15.701}, {37.625, 15.701}, {36.887, 15.275}}, 2, true);
  const ArcSpacing spacing;
  const PhysicalModel physical = buildPhysicalModel(b.graph(), spacing);
  const map_processing::LaneArc& out = b.graph().arc(east);
  const map_processing::LaneArc& in = b.graph().arc(west);
  const double wait_at = in.length - physical.holds->hold(west, b.id("w"));
  const map_processing::Polyline stop = slice(in.points, wait_at - 0.01, wait_at);
  const Shape waiting = footprintAt(stop.back(), headingOf(stop.back() - stop.front()), kLength, kWidth);
  double closest = 1e9;
  for (double s = 0.0; s + 0.01 <= physical.holds->hold(east, b.id("w")); s += 0.01)
  {
    const map_processing::Polyline step = slice(out.points, s, s + 0.01);
    closest = std::min(closest, shapeDistance(waiting, footprintAt(step.front(), headingOf(step.back() - step.front()),
                                                                   kLength, kWidth)));
  }
  EXPECT_GE(closest, spacing.clearance + spacing.tracking - 1e-3);
}

TEST(ConflictZonesTest, QueuesRoundABendKeepOnePlaceBeyondItAndNoneAtIt)
{
  // An L-shaped lane, 8 m up and 6 m across (vmac2011's lane from Loading-B's aisle to the trucks' corridor):
  // vehicles turn in place at its corner, so nobody waits within a separation of it, and only one is sent
  // round it at a time (one place beyond it); the section vehicles enter by queues as a straight lane does.
  GraphBuilder b;
  b.node("n0", 0, 0);
  b.node("n1", 6, 8);
  b.curvedArc("n0", "n1", {0, 8}, 20);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  const ArcSpacing spacing;
  const map_processing::Point2 corner{0, 8};
  const map_processing::LaneArc& arc = physical.model->graph().arc(0);
  for (const map_processing::NodeId from : {arc.from, arc.to})
  {
    const map_processing::Polyline along =
      from == arc.from ? arc.points : map_processing::Polyline(arc.points.rbegin(), arc.points.rend());
    ASSERT_EQ(ArcHolds::sharpBends(along).size(), 1u);
    std::vector<double> places;
    for (std::size_t k = 0;; ++k)
    {
      const double s = physical.holds->holdPoint(0, from, k);
      if (!places.empty() && s == places.back())
        break;
      places.push_back(s);
    }
    const double bend = ArcHolds::sharpBends(along).front();
    ASSERT_GE(places.size(), 3u);
    EXPECT_GT(places[0], bend);  // the front, beyond the corner
    for (std::size_t k = 1; k < places.size(); ++k)
      EXPECT_LT(places[k], bend) << "place " << k;  // the rest before it
    for (double s : places)
      EXPECT_GE(map_processing::distance(slice(along, s, s).front(), corner), spacing.separation() - 1e-9);
  }
  EXPECT_EQ(physical.holds->slots(0), 4u);
}

TEST(ConflictZonesTest, HoldsKeepAWaitingVehicleClearOfATurningOne)
{
  // A plain crossing: a vehicle waiting on an arm must be clear of one turning at the centre, and of the
  // bumper of one driving through.
  const GraphBuilder b = testing::crossingLayout();
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  const double half_diagonal = 0.5 * std::hypot(kLength, kWidth);
  for (const map_processing::LaneArc& arc : b.graph().arcs())
    if (arc.from == b.id("X"))
    {
      EXPECT_GE(physical.holds->hold(arc.id, arc.from), half_diagonal + 0.381 + 0.1 - 1e-6) << "arc " << arc.id;
      EXPECT_LE(physical.holds->hold(arc.id, arc.from), std::hypot(kLength, kWidth) + 0.3) << "arc " << arc.id;
    }
  EXPECT_TRUE(physical.cramped.empty());
}

TEST(ConflictZonesTest, AStationBesideALaneIsMergedWithIt)
{
  // A station 0.5 m beside a lane it is not attached to: vehicles there touch those passing.
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("c", 3, 0);
  b.node("d", 3, 3);
  b.node("S", 2, 0.5, map_processing::NodeKind::Loading);
  b.arc("a", "c", 2);
  b.arc("c", "d", 2);
  b.arc("d", "S", 2);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  ASSERT_EQ(physical.cramped.size(), 1u);
  EXPECT_EQ(physical.cramped.front().endpoint, b.id("S"));
}

TEST(ConflictZonesTest, FixedPartitionOnlyGrowsHolds)
{
  const GraphBuilder b = testing::dockRowLayout(3, 2.0, 0.8);
  const ResourceModel legacy(b.graph(), testing::kVehicleLength, testing::kVehicleGap);
  const ResourcePartition partition = legacy.partition();
  const ZoneLayout layout = layoutZones(b.graph(), ArcSpacing(), &partition);
  EXPECT_EQ(layout.partition.group, partition.group);
  EXPECT_EQ(layout.partition.arc_owner, partition.arc_owner);
  EXPECT_TRUE(layout.cramped.empty());
  const ArcHolds holds(legacy, ArcSpacing());
  for (const map_processing::LaneArc& arc : b.graph().arcs())
    EXPECT_DOUBLE_EQ(holds.hold(arc.id, arc.from), layout.hold_from[arc.id]);
  ResourcePartition wrong = partition;
  wrong.group.pop_back();
  EXPECT_THROW(layoutZones(b.graph(), ArcSpacing(), &wrong), std::invalid_argument);
}

TEST(ConflictZonesTest, Vmac2011StationsOnShortSpursAreNotTheirJunctions)
{
  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(TASK_SCHEDULER_MAPS) + "/vmac2011.mif"), map_processing::GraphParams());
  const PhysicalModel physical = buildPhysicalModel(graph, ArcSpacing());
  EXPECT_TRUE(physical.cramped.empty());
  for (const char* name : {"Loading-A", "Loading-B", "Loading-C", "Truck-1", "Truck-2", "Dock-1", "Dock-4"})
  {
    const NodeId station = graph.findStation(name);
    ASSERT_NE(station, map_processing::kNoNode) << name;
    EXPECT_EQ(resourceOf(physical, station).nodes, std::vector<NodeId>{station}) << name;
  }
  EXPECT_TRUE(wellFormed(*physical.model).well_formed) << wellFormed(*physical.model).line;
}

TEST(ConflictZonesTest, RouteGeometryAcrossAnEndpointsSpur)
{
  const GraphBuilder b = testing::dockRowLayout(2, 2.2, 0.8);
  const PhysicalModel physical = buildPhysicalModel(b.graph(), ArcSpacing());
  const map_processing::GraphPath in = b.graph().shortestPath(b.id("S"), b.id("D2"));
  const std::vector<StageGeometry> stages = routeGeometry(*physical.model, in);
  // ... J2 (node), then the dock's stage from J2 along the spur to D2, with no arc stage between.
  ASSERT_GE(stages.size(), 2u);
  const StageGeometry& junction = stages[stages.size() - 2];
  const StageGeometry& dock = stages.back();
  EXPECT_EQ(junction.nodes, std::vector<NodeId>{b.id("J2")});
  EXPECT_EQ(dock.nodes, std::vector<NodeId>{b.id("D2")});
  EXPECT_NEAR(dock.node_s.front(), 0.8, 1e-9);
  EXPECT_NEAR(dock.length, 0.8, 1e-9);
  // Out again: the dock's stage runs from D2 to J2, where the route starts over from the dock.
  const map_processing::GraphPath out = b.graph().shortestPath(b.id("D2"), b.id("S"));
  const StagedRoute staged = physical.model->stages(out);
  EXPECT_EQ(staged.exits.front(), b.id("D2"));
  const std::vector<StageGeometry> leaving = routeGeometry(*physical.model, out);
  EXPECT_EQ(leaving.front().nodes, std::vector<NodeId>{b.id("D2")});
  EXPECT_NEAR(leaving.front().length, 0.8, 1e-9);
  EXPECT_EQ(leaving[1].nodes, std::vector<NodeId>{b.id("J2")});
}

}  // namespace
}  // namespace task_scheduler
