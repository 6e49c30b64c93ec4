#pragma once
/// Writing a lane graph for people and other tools: YAML (the format of `map_tool --yaml`) and
/// Graphviz DOT.
#include <ostream>
#include <string>

#include "map_processing/lane_graph.h"

namespace map_processing
{
/// Lower-case kind name: intersection, loading, unloading, dock.
const char* nodeKindName(NodeKind kind);

/// YAML with `nodes` (id, x, y, kind, name) and `arcs` (id, from, to, length, capacity, oneway, points).
void writeYaml(const LaneGraph& graph, std::ostream& out);

/// Graphviz DOT, nodes pinned at their map positions (render with `neato -n2`).
void writeDot(const LaneGraph& graph, std::ostream& out);

/// The summary line of `map_tool`: "nodes=N arcs=M loading=L unloading=U docks=D components=C".
std::string summaryLine(const LaneGraph& graph);

}  // namespace map_processing
