#pragma once
/// Where a route really branches: which ways out of a node lead into a cul-de-sac (the part of the lane graph
/// beyond the node has no cycle, so all traffic in it comes back through the node: a station spur, a dead-end
/// aisle). A vehicle leaving a dead end has no choice of way until it reaches a node with two ways on that are not
/// cul-de-sacs: that far its way is known whatever it does next.
#include <vector>

#include "map_processing/lane_graph.h"

namespace task_scheduler
{
class Branching
{
public:
  explicit Branching(const map_processing::LaneGraph& graph);

  /// Whether leaving node by arc leads into a cul-de-sac.
  bool culDeSac(map_processing::NodeId node, map_processing::ArcId arc) const;
  /// Whether a vehicle arriving at node by arc (or starting there: kNoArc) has two ways on or more, besides back the
  /// way it came, that are not cul-de-sacs.
  bool choicePoint(map_processing::NodeId node, map_processing::ArcId arrived_by) const;

private:
  const map_processing::LaneGraph* graph_;
  std::vector<std::vector<char>> cul_de_sac_;  ///< per node, per entry of outArcs(node)
};

}  // namespace task_scheduler
