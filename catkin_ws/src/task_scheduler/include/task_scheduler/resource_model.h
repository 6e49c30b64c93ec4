#pragma once
/// The resources the supervisor allocates, and how a route through the lane graph uses them (paper Section VI).
///
/// The model is a conjunctive resource allocation system (RAS):
/// - Every lane node is a resource of capacity 1: the zone where a vehicle turns or stops.
/// - Nodes closer than mergeDistance() (vehicle length + gap) would let two vehicles' footprints overlap, so they
///   are one resource, a cluster (union-find, transitively), also of capacity 1. An arc shorter than that distance
///   has both ends in one cluster and belongs to it.
/// - Every other arc is a resource of capacity arc.capacity. A vehicle on an arc travels one way along it
///   (Direction::Forward is arc.from -> arc.to); a two-way arc holds vehicles of one direction at a time, a one-way
///   arc only Forward ones. Vehicles on an arc keep their order (no overtaking).
/// - A route (a node path) is a sequence of stages, each a resource and, on arcs, a direction; consecutive
///   repeats are collapsed, so consecutive stages always differ. A vehicle holds the resource of its current stage
///   and acquires the next one before releasing it.
/// Two vehicles whose lanes cross without a common node, or a vehicle stopped on a node lying close to another
/// arc's middle, are not modelled: the lane builder splits crossings into nodes.
///
/// The model can also be given its grouping outright (ResourcePartition), as buildPhysicalModel() derives it from
/// the vehicles' footprints. There an arc may belong to the resource of one of its ends only: the spur of an
/// endpoint (station, truck, dock) too short to stop on joins the endpoint, not the junction it leaves from. A
/// route then goes from the junction's stage straight to the endpoint's, with no arc stage between.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "map_processing/lane_graph.h"

namespace task_scheduler
{
using ResourceId = std::uint32_t;
constexpr ResourceId kNoResource = std::numeric_limits<ResourceId>::max();

enum class ResourceKind : std::uint8_t
{
  Node,     ///< one lane node
  Cluster,  ///< lane nodes too close for two vehicles, with the short arcs between them
  Arc       ///< one lane arc
};

/// Which way a vehicle travels an arc resource; None on nodes and clusters.
enum class Direction : std::uint8_t
{
  None,
  Forward,  ///< arc.from -> arc.to
  Backward  ///< arc.to -> arc.from
};

/// One allocatable resource.
struct Resource
{
  ResourceId id = 0;
  ResourceKind kind = ResourceKind::Node;
  std::uint32_t capacity = 1;                 ///< vehicles held at once: 1 for nodes and clusters
  bool oneway = false;                        ///< arcs: Forward travel only
  map_processing::ArcId arc = 0;              ///< arcs: the lane arc
  std::vector<map_processing::NodeId> nodes;  ///< nodes and clusters: the lane nodes covered
  std::vector<map_processing::ArcId> arcs;    ///< clusters: the short arcs inside
};

/// One step of a route: the resource held and, on an arc, the direction of travel.
struct Stage
{
  ResourceId resource = kNoResource;
  Direction direction = Direction::None;

  bool operator==(const Stage& other) const { return resource == other.resource && direction == other.direction; }
  bool operator!=(const Stage& other) const { return !(*this == other); }
};

/// A route as stages, with where the vehicle leaves each one.
struct StagedRoute
{
  std::vector<Stage> stages;
  /// exits[i]: the route's node at which stage i is left (for the last stage, the route's last node); for a node
  /// or cluster stage, its last node on the route.
  std::vector<map_processing::NodeId> exits;
};

/// Which lane nodes and arcs make one resource.
struct ResourcePartition
{
  /// Per node: a node standing for its resource; nodes with the same one are one resource (a cluster if several).
  std::vector<map_processing::NodeId> group;
  /// Per arc: kNoNode for an arc resource of its own (even between two nodes of one cluster, a loop), else an end
  /// of the arc whose resource the arc belongs to.
  std::vector<map_processing::NodeId> arc_owner;
};

/// Resources of one lane graph for one vehicle size.
class ResourceModel
{
public:
  /// @param graph          the lane graph (copied)
  /// @param vehicle_length metres
  /// @param vehicle_gap    metres kept between vehicles; nodes closer than length + gap are merged
  /// @throws std::invalid_argument if length + gap is not positive and finite
  /// @param merge_arc      arcs (besides the short ones) whose two ends must be one resource, e.g. arcs on which
  ///                       no vehicle can stop clear of both ends; none if empty
  /// @param merge_nodes    further pairs of nodes that must be one resource (vehicles on them could touch)
  ResourceModel(map_processing::LaneGraph graph, double vehicle_length, double vehicle_gap,
                std::function<bool(const map_processing::LaneArc&)> merge_arc = {},
                const std::vector<std::pair<map_processing::NodeId, map_processing::NodeId>>& merge_nodes = {});
  /// Resources as partition groups them; mergeDistance() is then 0.
  /// @throws std::invalid_argument if the partition's sizes do not match the graph, a group names no node of it,
  ///         or an arc owner is not an end of its arc
  ResourceModel(map_processing::LaneGraph graph, const ResourcePartition& partition);

  /// The lane graph the resources were built from.
  const map_processing::LaneGraph& graph() const { return graph_; }
  /// Distance below which nodes are one resource (0 if the model was given its partition).
  double mergeDistance() const { return merge_distance_; }

  /// All resources; resource i is resources()[i].
  const std::vector<Resource>& resources() const { return resources_; }
  /// One resource. @throws std::out_of_range
  const Resource& resource(ResourceId id) const { return resources_.at(id); }
  /// Whether a resource is an arc (the kind with directions and queues).
  bool isArc(ResourceId id) const { return resources_[id].kind == ResourceKind::Arc; }
  /// The node or cluster resource covering a lane node.
  ResourceId nodeResource(map_processing::NodeId node) const { return node_resource_.at(node); }
  /// The arc's own resource, or the cluster it lies in.
  ResourceId arcResource(map_processing::ArcId arc) const { return arc_resource_.at(arc); }

  /// The stage of travelling along arc leaving from node (a cluster stage for short arcs).
  /// @throws std::invalid_argument if node is not an end of arc or travel that way is not allowed
  Stage arcStage(map_processing::ArcId arc, map_processing::NodeId from) const;
  /// The node at which an arc stage is left. @throws std::invalid_argument if not an arc stage
  map_processing::NodeId exitNode(const Stage& stage) const;

  /// The stages of a path (its arcs in travel order). @throws std::invalid_argument if it is empty, its arcs do
  /// not join its nodes, or it travels a one-way arc backwards
  StagedRoute stages(const map_processing::GraphPath& path) const;
  /// The stages of a node path, taking the shortest allowed arc between consecutive nodes.
  /// @throws std::invalid_argument if it is empty or two consecutive nodes are not joined
  StagedRoute stages(const std::vector<map_processing::NodeId>& nodes) const;

  /// The grouping of nodes and arcs into resources (each group named by its resource's first node).
  ResourcePartition partition() const;

  /// Human-readable name for messages: "node 3", "cluster {3, 4}", "arc 5 (3-4)", and for an endpoint with its
  /// spur "node 3 with arc 7".
  std::string describe(ResourceId id) const;

private:
  void build(const ResourcePartition& partition);

  map_processing::LaneGraph graph_;
  double merge_distance_;
  std::vector<Resource> resources_;
  std::vector<ResourceId> node_resource_;
  std::vector<ResourceId> arc_resource_;
};

}  // namespace task_scheduler
