#pragma once
/// Shortest paths and distance fields of one lane graph, kept once computed. The mission planner asks for the same
/// ones at every dispatch (each vehicle's way to each loading station, each station's to its trucks): with 50
/// vehicles and 150 stations that was 15,000 searches per dispatch. The answers are LaneGraph's own, ties
/// included, so nothing planned changes. The graph must outlive the cache and not change while it is used.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "map_processing/lane_graph.h"

namespace map_processing
{
class PathCache
{
public:
  /// max_entries: paths kept at most (distance fields count a path per 16 nodes), see trim().
  explicit PathCache(const LaneGraph& graph, std::size_t max_entries = 100000);

  const LaneGraph& graph() const { return *graph_; }
  /// graph().shortestPath(from, to). The reference stays valid until trim().
  const GraphPath& shortestPath(NodeId from, NodeId to);
  /// graph().distancesFrom(from). The reference stays valid until trim().
  const std::vector<double>& distancesFrom(NodeId from);
  /// Starts over if more than max_entries are kept: call it where no answer is in use (before a dispatch).
  void trim();

private:
  const LaneGraph* graph_;
  std::size_t max_entries_;
  std::unordered_map<std::uint64_t, GraphPath> paths_;
  std::unordered_map<NodeId, std::vector<double>> fields_;
};

}  // namespace map_processing
