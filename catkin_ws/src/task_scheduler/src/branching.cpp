#include "task_scheduler/branching.h"

#include <limits>
#include <numeric>

namespace task_scheduler
{
using map_processing::ArcId;
using map_processing::NodeId;

namespace
{
NodeId findRoot(std::vector<NodeId>& parent, NodeId x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

Branching::Branching(const map_processing::LaneGraph& graph) : graph_(&graph)
{
  const std::size_t nodes = graph.nodes().size();
  cul_de_sac_.resize(nodes);
  std::vector<NodeId> parent(nodes);
  std::vector<std::size_t> node_count(nodes), arc_count(nodes);
  for (NodeId cut = 0; cut < nodes; ++cut)
  {
    // Components of the graph without `cut`, arcs taken as undirected; a component is a tree if it has one arc
    // fewer than nodes.
    std::iota(parent.begin(), parent.end(), 0u);
    for (const map_processing::LaneArc& arc : graph.arcs())
      if (arc.from != cut && arc.to != cut)
        parent[findRoot(parent, arc.from)] = findRoot(parent, arc.to);
    std::fill(node_count.begin(), node_count.end(), 0);
    std::fill(arc_count.begin(), arc_count.end(), 0);
    for (NodeId n = 0; n < nodes; ++n)
      if (n != cut)
        ++node_count[findRoot(parent, n)];
    for (const map_processing::LaneArc& arc : graph.arcs())
      if (arc.from != cut && arc.to != cut)
        ++arc_count[findRoot(parent, arc.from)];
    for (ArcId a : graph.outArcs(cut))
    {
      const NodeId far = graph.otherEnd(a, cut);
      const NodeId root = far == cut ? far : findRoot(parent, far);
      cul_de_sac_[cut].push_back(far != cut && arc_count[root] + 1 == node_count[root] ? 1 : 0);
    }
  }
}

bool Branching::culDeSac(NodeId node, ArcId arc) const
{
  const std::vector<ArcId>& out = graph_->outArcs(node);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k] == arc)
      return cul_de_sac_[node][k] != 0;
  return false;
}

bool Branching::choicePoint(NodeId node, ArcId arrived_by) const
{
  const std::vector<ArcId>& out = graph_->outArcs(node);
  int ways = 0;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k] != arrived_by && !cul_de_sac_[node][k])
      ++ways;
  return ways >= 2;
}

}  // namespace task_scheduler
