#include <gtest/gtest.h>

#include <stdexcept>

#include "task_scheduler/resource_model.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace
{
using testing::GraphBuilder;
using testing::kVehicleGap;
using testing::kVehicleLength;

TEST(ResourceModelTest, DistantNodesAndLongArcsAreOwnResources)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 3, 0);
  b.node("c", 3, 4);
  b.arc("a", "b", 2);
  b.arc("b", "c", 3, true);
  const ResourceModel model(b.graph(), kVehicleLength, kVehicleGap);
  ASSERT_EQ(model.resources().size(), 5u);
  EXPECT_DOUBLE_EQ(model.mergeDistance(), kVehicleLength + kVehicleGap);
  EXPECT_EQ(model.resource(model.nodeResource(b.id("a"))).kind, ResourceKind::Node);
  EXPECT_EQ(model.resource(model.nodeResource(b.id("a"))).capacity, 1u);
  const Resource& ab = model.resource(model.arcResource(0));
  EXPECT_EQ(ab.kind, ResourceKind::Arc);
  EXPECT_EQ(ab.capacity, 2u);
  EXPECT_FALSE(ab.oneway);
  EXPECT_TRUE(model.resource(model.arcResource(1)).oneway);
  EXPECT_EQ(model.describe(model.arcResource(1)), "arc 1 (1-2)");
  EXPECT_EQ(model.describe(model.nodeResource(b.id("c"))), "node 2");
}

TEST(ResourceModelTest, CloseNodesMergeTransitivelyWithTheirShortArcs)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 1.0, 0);  // 1.0 < 1.262 from a
  b.node("c", 2.0, 0);  // 1.0 from b, 2.0 from a: joined through b
  b.node("d", 5, 0);
  b.arc("a", "b");
  b.arc("b", "c");
  b.arc("c", "d");
  b.curvedArc("a", "c", {1.0, 3.0});  // long, between two nodes of the cluster: stays an arc resource
  const ResourceModel model(b.graph(), kVehicleLength, kVehicleGap);
  const ResourceId cluster = model.nodeResource(b.id("a"));
  EXPECT_EQ(model.nodeResource(b.id("b")), cluster);
  EXPECT_EQ(model.nodeResource(b.id("c")), cluster);
  EXPECT_NE(model.nodeResource(b.id("d")), cluster);
  EXPECT_EQ(model.resource(cluster).kind, ResourceKind::Cluster);
  EXPECT_EQ(model.resource(cluster).capacity, 1u);
  EXPECT_EQ(model.resource(cluster).nodes, (std::vector<map_processing::NodeId>{0, 1, 2}));
  EXPECT_EQ(model.resource(cluster).arcs, (std::vector<map_processing::ArcId>{0, 1}));
  EXPECT_EQ(model.arcResource(0), cluster);
  EXPECT_EQ(model.arcResource(1), cluster);
  EXPECT_EQ(model.resource(model.arcResource(2)).kind, ResourceKind::Arc);
  EXPECT_EQ(model.resource(model.arcResource(3)).kind, ResourceKind::Arc);
  EXPECT_EQ(model.describe(cluster), "cluster {0, 1, 2}");
  // Two nodes, three arcs: cluster, node d, arcs c-d and the curved one.
  EXPECT_EQ(model.resources().size(), 4u);
}

TEST(ResourceModelTest, RoutesBecomeStagesWithDirectionsAndCollapsedRepeats)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 1.0, 0);
  b.node("c", 4, 0);
  b.node("d", 4, 4);
  b.arc("a", "b");
  b.arc("b", "c");
  b.arc("d", "c");
  const ResourceModel model(b.graph(), kVehicleLength, kVehicleGap);
  const StagedRoute route = model.stages(b.path({"a", "b", "c", "d"}));
  const ResourceId ab = model.nodeResource(b.id("a"));
  ASSERT_EQ(route.stages.size(), 5u);  // {a,b} cluster once, b-c, c, c-d backwards, d
  EXPECT_EQ(route.stages[0], (Stage{ab, Direction::None}));
  EXPECT_EQ(route.stages[1], (Stage{model.arcResource(1), Direction::Forward}));
  EXPECT_EQ(route.stages[2], (Stage{model.nodeResource(b.id("c")), Direction::None}));
  EXPECT_EQ(route.stages[3], (Stage{model.arcResource(2), Direction::Backward}));
  EXPECT_EQ(route.stages[4], (Stage{model.nodeResource(b.id("d")), Direction::None}));
  EXPECT_EQ(route.exits, (std::vector<map_processing::NodeId>{b.id("b"), b.id("c"), b.id("c"), b.id("d"), b.id("d")}));
  EXPECT_EQ(model.exitNode(route.stages[3]), b.id("d"));
  EXPECT_EQ(model.stages(b.path({"c"})).stages.size(), 1u);
}

TEST(ResourceModelTest, InvalidRoutesAreRejected)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 3, 0);
  b.node("c", 6, 0);
  b.arc("a", "b", 1, true);
  b.arc("b", "c");
  const ResourceModel model(b.graph(), kVehicleLength, kVehicleGap);
  EXPECT_THROW(model.stages(std::vector<map_processing::NodeId>{}), std::invalid_argument);
  EXPECT_THROW(model.stages(b.path({"b", "a"})), std::invalid_argument);  // one-way
  EXPECT_THROW(model.stages(b.path({"a", "c"})), std::invalid_argument);  // not adjacent
  map_processing::GraphPath wrong;
  wrong.nodes = {b.id("b"), b.id("c")};
  wrong.arcs = {0};
  EXPECT_THROW(model.stages(wrong), std::invalid_argument);
  EXPECT_THROW(model.exitNode(Stage{model.nodeResource(0), Direction::None}), std::invalid_argument);
  EXPECT_THROW(ResourceModel(b.graph(), 0.0, 0.0), std::invalid_argument);
}

TEST(ResourceModelTest, ParallelArcsAreDistinctResources)
{
  GraphBuilder b;
  b.node("a", 0, 0);
  b.node("b", 3, 0);
  b.curvedArc("a", "b", {1.5, 1.0}, 1, true);
  b.curvedArc("b", "a", {1.5, -1.0}, 1, true);
  const ResourceModel model(b.graph(), kVehicleLength, kVehicleGap);
  EXPECT_NE(model.arcResource(0), model.arcResource(1));
  const StagedRoute there = model.stages(b.path({"a", "b"}));
  const StagedRoute back = model.stages(b.path({"b", "a"}));
  EXPECT_EQ(there.stages[1].resource, model.arcResource(0));
  EXPECT_EQ(back.stages[1].resource, model.arcResource(1));
  EXPECT_EQ(back.stages[1].direction, Direction::Forward);
}

}  // namespace
}  // namespace task_scheduler
