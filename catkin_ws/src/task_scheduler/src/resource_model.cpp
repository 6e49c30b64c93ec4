#include "task_scheduler/resource_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace task_scheduler
{
using map_processing::ArcId;
using map_processing::GraphPath;
using map_processing::LaneArc;
using map_processing::LaneGraph;
using map_processing::NodeId;

namespace
{
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }

  std::size_t find(std::size_t x)
  {
    while (parent_[x] != x)
    {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  void join(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    // The smaller root survives, so that cluster numbering follows node ids.
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

void appendStage(StagedRoute& route, Stage stage, NodeId exit)
{
  if (!route.stages.empty() && route.stages.back() == stage)
  {
    route.exits.back() = exit;
    return;
  }
  route.stages.push_back(stage);
  route.exits.push_back(exit);
}

}  // namespace

ResourceModel::ResourceModel(LaneGraph graph, double vehicle_length, double vehicle_gap,
                             std::function<bool(const map_processing::LaneArc&)> merge_arc,
                             const std::vector<std::pair<NodeId, NodeId>>& merge_nodes)
  : graph_(std::move(graph)), merge_distance_(vehicle_length + vehicle_gap)
{
  if (!(merge_distance_ > 0.0) || !std::isfinite(merge_distance_))
    throw std::invalid_argument("ResourceModel: vehicle_length + vehicle_gap must be positive and finite");

  const auto& nodes = graph_.nodes();
  DisjointSets sets(nodes.size());
  // A sweep along x keeps merging near-linear in the node count on real maps.
  std::vector<NodeId> by_x(nodes.size());
  std::iota(by_x.begin(), by_x.end(), 0u);
  std::sort(by_x.begin(), by_x.end(),
            [&nodes](NodeId a, NodeId b) { return nodes[a].position.x < nodes[b].position.x; });
  for (std::size_t i = 0; i < by_x.size(); ++i)
    for (std::size_t j = i + 1; j < by_x.size(); ++j)
    {
      const auto& a = nodes[by_x[i]].position;
      const auto& b = nodes[by_x[j]].position;
      if (b.x - a.x >= merge_distance_)
        break;
      if (map_processing::distance(a, b) < merge_distance_)
        sets.join(by_x[i], by_x[j]);
    }
  const auto merged = [&](const LaneArc& arc) { return arc.length < merge_distance_ || (merge_arc && merge_arc(arc)); };
  for (const LaneArc& arc : graph_.arcs())
    if (merged(arc))
      sets.join(arc.from, arc.to);
  for (const auto& [a, b] : merge_nodes)
    sets.join(a, b);

  ResourcePartition partition;
  for (NodeId n = 0; n < nodes.size(); ++n)
    partition.group.push_back(static_cast<NodeId>(sets.find(n)));
  for (const LaneArc& arc : graph_.arcs())
    partition.arc_owner.push_back(merged(arc) ? arc.from : map_processing::kNoNode);
  build(partition);
}

ResourceModel::ResourceModel(LaneGraph graph, const ResourcePartition& partition)
  : graph_(std::move(graph)), merge_distance_(0.0)
{
  if (partition.group.size() != graph_.nodes().size() || partition.arc_owner.size() != graph_.arcs().size())
    throw std::invalid_argument("ResourceModel: the partition has " + std::to_string(partition.group.size()) +
                                " nodes and " + std::to_string(partition.arc_owner.size()) + " arcs, the graph " +
                                std::to_string(graph_.nodes().size()) + " and " + std::to_string(graph_.arcs().size()));
  for (NodeId g : partition.group)
    if (g >= graph_.nodes().size())
      throw std::invalid_argument("ResourceModel: partition group " + std::to_string(g) + " is no node");
  for (const LaneArc& arc : graph_.arcs())
  {
    const NodeId owner = partition.arc_owner[arc.id];
    if (owner != map_processing::kNoNode && owner != arc.from && owner != arc.to)
      throw std::invalid_argument("ResourceModel: arc " + std::to_string(arc.id) + " is owned by node " +
                                  std::to_string(owner) + ", not one of its ends");
  }
  build(partition);
}

void ResourceModel::build(const ResourcePartition& partition)
{
  const auto& nodes = graph_.nodes();
  // Groups may name any node of theirs: resolve them through each other, so that equal groups are one set.
  DisjointSets sets(nodes.size());
  for (NodeId n = 0; n < nodes.size(); ++n)
    sets.join(n, partition.group[n]);
  node_resource_.assign(nodes.size(), kNoResource);
  std::vector<ResourceId> root_resource(nodes.size(), kNoResource);
  for (NodeId n = 0; n < nodes.size(); ++n)
  {
    const std::size_t root = sets.find(n);
    if (root_resource[root] == kNoResource)
    {
      Resource r;
      r.id = static_cast<ResourceId>(resources_.size());
      root_resource[root] = r.id;
      resources_.push_back(std::move(r));
    }
    node_resource_[n] = root_resource[root];
    resources_[node_resource_[n]].nodes.push_back(n);
  }

  arc_resource_.assign(graph_.arcs().size(), kNoResource);
  for (const LaneArc& arc : graph_.arcs())
  {
    const NodeId owner = partition.arc_owner[arc.id];
    if (owner != map_processing::kNoNode)
    {
      arc_resource_[arc.id] = node_resource_[owner];
      resources_[arc_resource_[arc.id]].arcs.push_back(arc.id);
      continue;
    }
    Resource r;
    r.id = static_cast<ResourceId>(resources_.size());
    r.kind = ResourceKind::Arc;
    r.capacity = std::max<std::uint32_t>(1, arc.capacity);
    r.oneway = arc.oneway;
    r.arc = arc.id;
    arc_resource_[arc.id] = r.id;
    resources_.push_back(std::move(r));
  }
  for (Resource& r : resources_)
    if (r.kind != ResourceKind::Arc)
      r.kind = r.nodes.size() > 1 || !r.arcs.empty() ? ResourceKind::Cluster : ResourceKind::Node;
}

Stage ResourceModel::arcStage(ArcId arc_id, NodeId from) const
{
  const LaneArc& arc = graph_.arc(arc_id);
  if (from != arc.from && from != arc.to)
    throw std::invalid_argument("ResourceModel: node " + std::to_string(from) + " is not an end of arc " +
                                std::to_string(arc_id));
  if (arc.oneway && from != arc.from)
    throw std::invalid_argument("ResourceModel: arc " + std::to_string(arc_id) + " is one-way from node " +
                                std::to_string(arc.from));
  const ResourceId r = arc_resource_[arc_id];
  if (!isArc(r))
    return {r, Direction::None};
  return {r, from == arc.from ? Direction::Forward : Direction::Backward};
}

NodeId ResourceModel::exitNode(const Stage& stage) const
{
  if (stage.resource >= resources_.size() || !isArc(stage.resource) || stage.direction == Direction::None)
    throw std::invalid_argument("ResourceModel::exitNode: not an arc stage");
  const LaneArc& arc = graph_.arc(resources_[stage.resource].arc);
  return stage.direction == Direction::Forward ? arc.to : arc.from;
}

StagedRoute ResourceModel::stages(const GraphPath& path) const
{
  if (path.nodes.empty())
    throw std::invalid_argument("ResourceModel: empty path");
  if (path.nodes.size() != path.arcs.size() + 1)
    throw std::invalid_argument("ResourceModel: path needs one more node than arcs");
  for (NodeId n : path.nodes)
    if (n >= graph_.nodes().size())
      throw std::invalid_argument("ResourceModel: unknown node " + std::to_string(n));
  StagedRoute route;
  appendStage(route, {node_resource_[path.nodes[0]], Direction::None}, path.nodes[0]);
  for (std::size_t i = 0; i < path.arcs.size(); ++i)
  {
    const ArcId a = path.arcs.at(i);
    if (a >= graph_.arcs().size())
      throw std::invalid_argument("ResourceModel: unknown arc " + std::to_string(a));
    const NodeId from = path.nodes[i];
    const NodeId to = path.nodes[i + 1];
    const LaneArc& arc = graph_.arc(a);
    if (!((arc.from == from && arc.to == to) || (arc.from == to && arc.to == from)))
      throw std::invalid_argument("ResourceModel: arc " + std::to_string(a) + " does not join nodes " +
                                  std::to_string(from) + " and " + std::to_string(to));
    const Stage along = arcStage(a, from);
    // An endpoint's spur belongs to the endpoint only: its stage is left at the endpoint's node.
    const bool spur = along.direction == Direction::None && along.resource != node_resource_[to];
    appendStage(route, along, spur ? from : to);
    appendStage(route, {node_resource_[to], Direction::None}, to);
  }
  return route;
}

StagedRoute ResourceModel::stages(const std::vector<NodeId>& nodes) const
{
  GraphPath path;
  path.nodes = nodes;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
  {
    if (nodes[i] >= graph_.nodes().size())
      throw std::invalid_argument("ResourceModel: unknown node " + std::to_string(nodes[i]));
    ArcId best = 0;
    bool found = false;
    for (ArcId a : graph_.outArcs(nodes[i]))
      if (graph_.otherEnd(a, nodes[i]) == nodes[i + 1] && (!found || graph_.arc(a).length < graph_.arc(best).length))
      {
        best = a;
        found = true;
      }
    if (!found)
      throw std::invalid_argument("ResourceModel: no arc from node " + std::to_string(nodes[i]) + " to node " +
                                  std::to_string(nodes[i + 1]));
    path.arcs.push_back(best);
  }
  return stages(path);
}

ResourcePartition ResourceModel::partition() const
{
  ResourcePartition out;
  for (NodeId n = 0; n < graph_.nodes().size(); ++n)
    out.group.push_back(resources_[node_resource_[n]].nodes.front());
  for (const LaneArc& arc : graph_.arcs())
  {
    const ResourceId r = arc_resource_[arc.id];
    out.arc_owner.push_back(isArc(r) ? map_processing::kNoNode : node_resource_[arc.from] == r ? arc.from : arc.to);
  }
  return out;
}

std::string ResourceModel::describe(ResourceId id) const
{
  const Resource& r = resources_.at(id);
  if (r.kind == ResourceKind::Arc)
  {
    const LaneArc& arc = graph_.arc(r.arc);
    return "arc " + std::to_string(r.arc) + " (" + std::to_string(arc.from) + "-" + std::to_string(arc.to) + ")";
  }
  if (r.kind == ResourceKind::Node)
    return "node " + std::to_string(r.nodes.front());
  if (r.nodes.size() == 1)
  {
    std::string text = "node " + std::to_string(r.nodes.front()) + " with arc";
    for (std::size_t i = 0; i < r.arcs.size(); ++i)
      text += (i ? ", " : " ") + std::to_string(r.arcs[i]);
    return text;
  }
  std::string text = "cluster {";
  for (std::size_t i = 0; i < r.nodes.size(); ++i)
    text += (i ? ", " : "") + std::to_string(r.nodes[i]);
  return text + "}";
}

}  // namespace task_scheduler
