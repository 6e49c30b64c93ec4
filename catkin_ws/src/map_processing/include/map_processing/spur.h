#pragma once
/// Dead ends: a station or truck at the end of a single lane (no branches, no other endpoint on it, two-way).
/// A vehicle inside keeps every other one out, for it could not come out past it: such a place serves one vehicle
/// at a time, which bounds and prices its work.
#include <optional>

#include "map_processing/lane_graph.h"

namespace map_processing
{
struct Spur
{
  NodeId mouth = kNoNode;  ///< the first node with more than two lanes, where the spur joins the rest
  double length = 0.0;     ///< metres from the mouth to the end
};

/// The spur node ends, if node is a dead end reached by such a lane.
std::optional<Spur> spurAt(const LaneGraph& graph, NodeId end);

}  // namespace map_processing
