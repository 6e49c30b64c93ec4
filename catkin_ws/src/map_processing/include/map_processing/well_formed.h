#pragma once
/// Whether a network is well-formed (Cap, Vokrinek and Kleiner, ICAPS 2015): every endpoint (loading
/// station, truck, dock) can be reached from every other without passing through a third one, so that a
/// vehicle waiting at an endpoint is in nobody's way. Checked on any directed graph with endpoints on
/// some of its vertices: the lane graph here (vertices are nodes), task_scheduler's resources there.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "map_processing/lane_graph.h"

namespace map_processing
{
/// A directed graph of vertices 0..next.size()-1 with endpoints on some of them.
struct EndpointGraph
{
  std::vector<std::vector<std::size_t>> next;  ///< per vertex, the vertices one move away
  std::vector<std::size_t> endpoint_vertex;    ///< per endpoint, the vertex it is on (several may share one)
};

/// An ordered pair of endpoints that cannot reach each other without passing others.
struct WellFormedBreak
{
  std::size_t from = 0;  ///< endpoint index
  std::size_t to = 0;    ///< endpoint index
  /// Endpoints on a way from `from` to `to` that passes the fewest of them (or that share the vertex of
  /// `from` or `to`), ascending; empty if `to` cannot be reached at all.
  std::vector<std::size_t> through;
};

/// The outcome of a check.
struct WellFormedness
{
  std::vector<WellFormedBreak> breaks;  ///< every failing pair, by from then to
  std::vector<std::size_t> offenders;   ///< endpoints in some break's `through`, ascending, each once
  bool wellFormed() const { return breaks.empty(); }
};

/// Checks every ordered pair of endpoints (a 0-1 breadth-first search per endpoint).
/// @throws std::invalid_argument if an adjacency or endpoint names a vertex that does not exist
WellFormedness checkWellFormed(const EndpointGraph& graph);

/// Whether a node is an endpoint: a loading station, a truck or a dock.
bool isEndpoint(const LaneNode& node);

/// The lane graph as an EndpointGraph: a vertex per node, moves along the arcs as they may be travelled,
/// one endpoint per endpoint node in node order (endpoint_nodes, if given, receives their nodes).
EndpointGraph endpointGraph(const LaneGraph& graph, std::vector<NodeId>* endpoint_nodes = nullptr);

/// A check's outcome in words, endpoints named by name(index).
struct WellFormedReport
{
  std::string line;                  ///< "well_formed=yes", or "well_formed=no offenders=Loading-B,Dock-2"
  std::vector<std::string> details;  ///< up to max_details breaks: "Dock-1 -> Truck-2 passes Loading-B"
};
WellFormedReport describe(const WellFormedness& result, const std::function<std::string(std::size_t)>& name,
                          std::size_t max_details = 5);

/// The lane graph's check in words, endpoints named by their stations.
WellFormedReport wellFormedReport(const LaneGraph& graph, std::size_t max_details = 5);

}  // namespace map_processing
