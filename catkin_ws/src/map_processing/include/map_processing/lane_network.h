#pragma once
/// An editable multigraph of lanes, the working form of a lane graph while it is built:
/// nodes and edges can be removed, split and merged, and ids stay stable (removed ones are
/// marked dead). toLaneGraph() compacts it into the immutable LaneGraph.
#include <cstddef>
#include <string>
#include <vector>

#include "map_processing/geometry.h"
#include "map_processing/graph_params.h"
#include "map_processing/lane_graph.h"

namespace map_processing
{
/// A node while building.
struct NetNode
{
  Point2 position;
  NodeKind kind = NodeKind::Intersection;
  std::string name;         ///< station name
  std::string pallet_type;  ///< Loading only
  int station_index = -1;   ///< index into Floorplan::stations, -1 for intersections
  bool alive = true;
  std::vector<int> edges;  ///< incident edges; a loop appears twice
};

/// An edge while building: a lane from node a to node b along points.
struct NetEdge
{
  int a = -1;
  int b = -1;
  Polyline points;  ///< from a's position to b's position
  bool alive = true;
  bool approach = false;  ///< a station's approach arc, not part of the lane network proper
  bool oneway = false;    ///< travelled from a to b only (one of a wide aisle's two lanes)
};

/// Editable lane multigraph.
class LaneNetwork
{
public:
  /// Adds an intersection; returns its id.
  int addNode(Point2 position);
  /// Adds an edge along points, whose ends are set to a's and b's positions (two points suffice;
  /// fewer become the straight segment between the nodes).
  int addEdge(int a, int b, Polyline points, bool approach = false);
  /// Removes an edge.
  void removeEdge(int e);
  /// Removes a node and its edges.
  void removeNode(int n);
  /// Moves a node; its edges' end points follow (their other points stay).
  void moveNode(int n, Point2 position);

  /// Node by id, dead or alive. Changing its edges or position directly breaks the edges' invariants:
  /// use the methods above for that.
  NetNode& node(int n) { return nodes_.at(n); }
  /// Node by id, dead or alive.
  const NetNode& node(int n) const { return nodes_.at(n); }
  /// Edge by id, dead or alive. Its points may be changed as long as they keep their two ends.
  NetEdge& edge(int e) { return edges_.at(e); }
  /// Edge by id, dead or alive.
  const NetEdge& edge(int e) const { return edges_.at(e); }
  /// Node ids ever handed out (dead ones included).
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  /// Edge ids ever handed out (dead ones included).
  int edgeCount() const { return static_cast<int>(edges_.size()); }

  /// Edge endpoints at a node (a loop counts twice).
  int degree(int n) const { return static_cast<int>(nodes_.at(n).edges.size()); }
  /// The other end of edge e seen from node n.
  int otherEnd(int e, int n) const;
  /// Length of an edge along its points.
  double length(int e) const { return polylineLength(edges_.at(e).points); }
  /// The points of e oriented to start at node n.
  Polyline pointsFrom(int e, int n) const;

  /// Splits edge e, whose point q lies on segment [points[segment], points[segment + 1]], at
  /// node `at` (a new intersection at q when at < 0). The two pieces end at the node's position,
  /// which may differ from q (the caller checks the clearance of what it asks for).
  /// @return the node at the split.
  int splitEdge(int e, std::size_t segment, Point2 q, int at = -1);

  /// Replaces a degree-2 intersection by one edge joining its two edges; refuses (false) when
  /// the node is not such, when either edge is one-way, or when the result would be a loop and
  /// allow_loop is false.
  bool suppressNode(int n, bool allow_loop);

  /// Whether line crosses an alive edge other than `except` between points of both (touching an edge's
  /// point does not count): vehicles on the two could meet there without a node to order them.
  bool crosses(const Polyline& line, int except = -1) const;

  /// Component label per node id (-1 for dead nodes), labels 0..count-1.
  std::vector<int> componentLabels(int* count = nullptr) const;

  /// The network as a LaneGraph: stations first (in file order), then intersections; every edge
  /// becomes an arc (one-way where the edge is) with capacity arcCapacity() (lane_builder.h).
  /// Loops are not allowed.
  LaneGraph toLaneGraph(const GraphParams& params) const;

private:
  void detach(int n, int e);

  std::vector<NetNode> nodes_;
  std::vector<NetEdge> edges_;
};

}  // namespace map_processing
