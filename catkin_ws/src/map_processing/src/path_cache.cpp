#include "map_processing/path_cache.h"

namespace map_processing
{
PathCache::PathCache(const LaneGraph& graph, std::size_t max_entries) : graph_(&graph), max_entries_(max_entries) {}

const GraphPath& PathCache::shortestPath(NodeId from, NodeId to)
{
  const std::uint64_t key = (static_cast<std::uint64_t>(from) << 32) | to;
  auto found = paths_.find(key);
  if (found != paths_.end())
    return found->second;
  return paths_.emplace(key, graph_->shortestPath(from, to)).first->second;
}

const std::vector<double>& PathCache::distancesFrom(NodeId from)
{
  auto found = fields_.find(from);
  if (found != fields_.end())
    return found->second;
  return fields_.emplace(from, graph_->distancesFrom(from)).first->second;
}

void PathCache::trim()
{
  if (paths_.size() > max_entries_)
    paths_.clear();
  if (fields_.size() * graph_->nodes().size() > max_entries_ * 16)  // a field: a path's worth per 16 nodes
    fields_.clear();
}

}  // namespace map_processing
