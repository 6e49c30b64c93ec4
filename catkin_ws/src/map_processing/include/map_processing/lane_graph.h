#pragma once
/// The lane graph all planning runs on (paper Section IV, Fig. 3).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "map_processing/fleet.h"
#include "map_processing/geometry.h"

namespace map_processing
{
enum class NodeKind
{
  Intersection,
  Loading,
  Unloading,
  Dock
};

using NodeId = std::uint32_t;
using ArcId = std::uint32_t;
constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

struct LaneNode
{
  NodeId id = 0;
  Point2 position;
  NodeKind kind = NodeKind::Intersection;
  std::string name;         ///< station name; empty for intersections
  std::string pallet_type;  ///< Loading only
};

/// A lane between two nodes. Two-way unless oneway, in which case it runs from -> to.
struct LaneArc
{
  ArcId id = 0;
  NodeId from = 0;
  NodeId to = 0;
  double length = 0.0;         ///< metres, along points
  std::uint32_t capacity = 1;  ///< vehicles it can hold at once, at least 1
  bool oneway = false;
  Polyline points;  ///< geometry from `from` to `to`, endpoints included
};

/// The vehicle the lanes are built for and the load it carries (centred, the load's length along the vehicle's),
/// carried with the graph so that the scheduler spaces vehicles for the same footprint the lanes keep clear.
struct VehicleFootprint
{
  double vehicle_length = kTableIVehicleLength;  ///< m
  double vehicle_width = kTableIVehicleWidth;    ///< m
  double load_length = 0.0;                      ///< m; 0 = no load beyond the vehicle
  double load_width = 0.0;                       ///< m
  /// What a vehicle covers, empty or loaded.
  double length(bool loaded) const { return loaded ? std::max(vehicle_length, load_length) : vehicle_length; }
  double width(bool loaded) const { return loaded ? std::max(vehicle_width, load_width) : vehicle_width; }
  /// The larger of the two: what lanes, spacing and holds keep clear, since an empty vehicle's resource is
  /// next to a loaded one's wherever the work takes them.
  double length() const { return length(true); }
  double width() const { return width(true); }
};

/// A path through the graph: arcs in travel order, with the nodes they visit.
struct GraphPath
{
  std::vector<ArcId> arcs;
  std::vector<NodeId> nodes;  ///< nodes.size() == arcs.size() + 1 when not empty
  double length = std::numeric_limits<double>::infinity();
  bool empty() const { return nodes.empty(); }
};

/// Nodes and arcs with the queries the planner and the scheduler need.
/// Ids are dense: node i is nodes()[i], arc j is arcs()[j].
class LaneGraph
{
public:
  NodeId addNode(Point2 position, NodeKind kind = NodeKind::Intersection, const std::string& name = "",
                 const std::string& pallet_type = "");
  /// Adds an arc; length is computed from points (which must start at from and end at to).
  ArcId addArc(NodeId from, NodeId to, Polyline points, std::uint32_t capacity, bool oneway);

  const std::vector<LaneNode>& nodes() const { return nodes_; }
  const std::vector<LaneArc>& arcs() const { return arcs_; }
  const LaneNode& node(NodeId id) const { return nodes_.at(id); }
  const LaneArc& arc(ArcId id) const { return arcs_.at(id); }

  /// The footprint the lanes were built for (GraphParams' vehicle and load).
  const VehicleFootprint& footprint() const { return footprint_; }
  void setFootprint(const VehicleFootprint& footprint) { footprint_ = footprint; }
  /// How the vehicles the lanes are built for move (GraphParams' motion).
  const VehicleMotion& motion() const { return motion_; }
  void setMotion(const VehicleMotion& motion) { motion_ = motion; }

  /// Arcs leaving a node in the direction of travel allowed (two-way arcs count both ways).
  const std::vector<ArcId>& outArcs(NodeId id) const { return out_.at(id); }
  /// The node at the other end of arc when leaving from node.
  NodeId otherEnd(ArcId arc, NodeId node) const;
  /// Whether the node is a station, truck or dock at a dead end (one arc leaves it).
  bool deadEndStation(NodeId id) const { return node(id).kind != NodeKind::Intersection && outArcs(id).size() == 1; }

  /// Node by station name, kNoNode if none.
  NodeId findStation(const std::string& name) const;
  /// Stations of one kind, in file order.
  std::vector<NodeId> stations(NodeKind kind) const;

  /// Number of connected components, arcs taken as undirected.
  int components() const;

  /// Shortest path (Dijkstra on arc length); empty path if unreachable.
  GraphPath shortestPath(NodeId from, NodeId to) const;
  /// A copy in which the given nodes and arcs are closed: ids stay, but no arc leads to, from or through them (for
  /// planning round vehicles broken down there). Unknown ids are ignored.
  LaneGraph closed(const std::vector<NodeId>& nodes, const std::vector<ArcId>& arcs) const;
  /// Shortest path that enters no node and takes no arc marked in the masks (indexed by node resp. arc id; `from`
  /// itself may be marked); empty path if there is none. @throws std::invalid_argument on masks of the wrong size
  GraphPath shortestPathAvoiding(NodeId from, NodeId to, const std::vector<char>& nodes_avoided,
                                 const std::vector<char>& arcs_avoided) const;
  /// Up to k shortest loopless paths, shortest first (Yen's algorithm).
  std::vector<GraphPath> kShortestPaths(NodeId from, NodeId to, std::size_t k) const;
  /// Shortest distances from one node to all nodes (infinity where unreachable).
  std::vector<double> distancesFrom(NodeId from) const;

private:
  std::vector<LaneNode> nodes_;
  std::vector<LaneArc> arcs_;
  std::vector<std::vector<ArcId>> out_;
  VehicleFootprint footprint_;
  VehicleMotion motion_;
  /// Arcs that may be traversed arriving at a node; the reverse graph for Yen's heuristic.
  std::vector<std::vector<ArcId>> in_;
};

}  // namespace map_processing
