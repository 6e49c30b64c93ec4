#include "map_processing/lane_graph.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <set>
#include <stdexcept>
#include <utility>

namespace map_processing
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ArcId kNoArc = std::numeric_limits<ArcId>::max();
/// Tolerance for arc polyline endpoints versus node positions, metres.
constexpr double kEndpointTolerance = 1e-6;

/// Search state reused across the many spur searches of one Yen query, so that each
/// search costs O(nodes visited) rather than O(graph).
struct SearchScratch
{
  SearchScratch(std::size_t node_count, std::size_t arc_count)
    : g(node_count, kInf), pred(node_count, kNoArc), node_blocked(node_count, 0), arc_blocked(arc_count, 0)
  {
  }

  /// Clears distances and predecessors written by the last search; blocked masks stay.
  void reset()
  {
    for (NodeId n : touched)
    {
      g[n] = kInf;
      pred[n] = kNoArc;
    }
    touched.clear();
  }

  std::vector<double> g;
  std::vector<ArcId> pred;
  std::vector<char> node_blocked;
  std::vector<char> arc_blocked;
  std::vector<NodeId> touched;
};

inline NodeId farEnd(const LaneArc& arc, NodeId node)
{
  return arc.from == node ? arc.to : arc.from;
}

/// Best-first search over adjacency from `from`. With a heuristic (lower bound of the remaining
/// distance to `to`, infinity where `to` is unreachable) it is A*, otherwise Dijkstra. Stops when
/// `to` is settled; to == kNoNode explores everything reachable. Returns whether `to` was reached.
/// Stale heap entries are skipped rather than using a closed set, so a heuristic that is only
/// admissible up to rounding still gives the shortest path.
bool search(const std::vector<std::vector<ArcId>>& adjacency, const std::vector<LaneArc>& arcs, NodeId from, NodeId to,
            const std::vector<double>* heuristic, SearchScratch& s)
{
  s.reset();
  auto h = [heuristic](NodeId n) { return heuristic ? (*heuristic)[n] : 0.0; };
  if (s.node_blocked[from] || h(from) == kInf)
    return false;

  using Entry = std::pair<double, NodeId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  s.g[from] = 0.0;
  s.touched.push_back(from);
  heap.emplace(h(from), from);
  while (!heap.empty())
  {
    const auto [key, u] = heap.top();
    heap.pop();
    if (key != s.g[u] + h(u))
      continue;
    if (u == to)
      return true;
    // Adjacency lists are in ascending arc id, and only a strict improvement replaces a
    // predecessor, so among equally long options the smaller arc id wins.
    for (ArcId a : adjacency[u])
    {
      if (s.arc_blocked[a])
        continue;
      const LaneArc& arc = arcs[a];
      const NodeId v = farEnd(arc, u);
      if (s.node_blocked[v])
        continue;
      const double hv = h(v);
      if (hv == kInf)
        continue;
      const double nd = s.g[u] + arc.length;
      if (nd < s.g[v])
      {
        if (s.g[v] == kInf)
          s.touched.push_back(v);
        s.g[v] = nd;
        s.pred[v] = a;
        heap.emplace(nd + hv, v);
      }
    }
  }
  return to == kNoNode ? true : s.g[to] < kInf;
}

/// Path to `to` from the predecessors of the last search (which must have reached it).
GraphPath extractPath(const std::vector<LaneArc>& arcs, NodeId from, NodeId to, const SearchScratch& s)
{
  GraphPath path;
  NodeId n = to;
  path.nodes.push_back(n);
  while (n != from)
  {
    const ArcId a = s.pred[n];
    path.arcs.push_back(a);
    n = farEnd(arcs[a], n);
    path.nodes.push_back(n);
  }
  std::reverse(path.arcs.begin(), path.arcs.end());
  std::reverse(path.nodes.begin(), path.nodes.end());
  path.length = 0.0;
  for (ArcId a : path.arcs)
    path.length += arcs[a].length;
  return path;
}

bool candidateLess(const GraphPath& a, const GraphPath& b)
{
  if (a.length != b.length)
    return a.length < b.length;
  return a.arcs < b.arcs;
}

}  // namespace

NodeId LaneGraph::addNode(Point2 position, NodeKind kind, const std::string& name, const std::string& pallet_type)
{
  LaneNode node;
  node.id = static_cast<NodeId>(nodes_.size());
  node.position = position;
  node.kind = kind;
  node.name = name;
  node.pallet_type = pallet_type;
  nodes_.push_back(std::move(node));
  out_.emplace_back();
  in_.emplace_back();
  return nodes_.back().id;
}

ArcId LaneGraph::addArc(NodeId from, NodeId to, Polyline points, std::uint32_t capacity, bool oneway)
{
  if (from >= nodes_.size() || to >= nodes_.size())
    throw std::invalid_argument("LaneGraph::addArc: unknown node " + std::to_string(from >= nodes_.size() ? from : to) +
                                " (graph has " + std::to_string(nodes_.size()) + " nodes)");
  if (from == to)
    throw std::invalid_argument("LaneGraph::addArc: arc from node " + std::to_string(from) + " to itself");
  if (capacity == 0)
    throw std::invalid_argument("LaneGraph::addArc: capacity must be at least 1 (arc " + std::to_string(from) + " -> " +
                                std::to_string(to) + ")");
  if (points.empty())
    points = {nodes_[from].position, nodes_[to].position};
  if (points.size() < 2)
    throw std::invalid_argument("LaneGraph::addArc: polyline of arc " + std::to_string(from) + " -> " +
                                std::to_string(to) + " needs at least 2 points");
  if (distance(points.front(), nodes_[from].position) > kEndpointTolerance ||
      distance(points.back(), nodes_[to].position) > kEndpointTolerance)
    throw std::invalid_argument("LaneGraph::addArc: polyline of arc " + std::to_string(from) + " -> " +
                                std::to_string(to) + " does not start and end at the node positions");
  const double length = polylineLength(points);
  if (!std::isfinite(length))
    throw std::invalid_argument("LaneGraph::addArc: polyline of arc " + std::to_string(from) + " -> " +
                                std::to_string(to) + " has non-finite length");

  LaneArc arc;
  arc.id = static_cast<ArcId>(arcs_.size());
  arc.from = from;
  arc.to = to;
  arc.length = length;
  arc.capacity = capacity;
  arc.oneway = oneway;
  arc.points = std::move(points);
  arcs_.push_back(std::move(arc));

  const ArcId id = arcs_.back().id;
  out_[from].push_back(id);
  in_[to].push_back(id);
  if (!oneway)
  {
    out_[to].push_back(id);
    in_[from].push_back(id);
  }
  return id;
}

NodeId LaneGraph::otherEnd(ArcId arc, NodeId node) const
{
  const LaneArc& a = arcs_.at(arc);
  if (a.from != node && a.to != node)
    throw std::invalid_argument("LaneGraph::otherEnd: node " + std::to_string(node) + " is not an end of arc " +
                                std::to_string(arc));
  return farEnd(a, node);
}

NodeId LaneGraph::findStation(const std::string& name) const
{
  if (name.empty())
    return kNoNode;
  for (const LaneNode& n : nodes_)
    if (n.name == name)
      return n.id;
  return kNoNode;
}

std::vector<NodeId> LaneGraph::stations(NodeKind kind) const
{
  std::vector<NodeId> ids;
  for (const LaneNode& n : nodes_)
    if (n.kind == kind)
      ids.push_back(n.id);
  return ids;
}

int LaneGraph::components() const
{
  std::vector<NodeId> parent(nodes_.size());
  for (NodeId i = 0; i < parent.size(); ++i)
    parent[i] = i;
  auto find = [&parent](NodeId x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  int count = static_cast<int>(nodes_.size());
  for (const LaneArc& a : arcs_)
  {
    const NodeId ra = find(a.from);
    const NodeId rb = find(a.to);
    if (ra != rb)
    {
      parent[ra] = rb;
      --count;
    }
  }
  return count;
}

GraphPath LaneGraph::shortestPath(NodeId from, NodeId to) const
{
  if (from >= nodes_.size() || to >= nodes_.size())
    throw std::out_of_range("LaneGraph::shortestPath: unknown node");
  SearchScratch s(nodes_.size(), arcs_.size());
  if (!search(out_, arcs_, from, to, nullptr, s))
    return {};
  return extractPath(arcs_, from, to, s);
}

LaneGraph LaneGraph::closed(const std::vector<NodeId>& nodes, const std::vector<ArcId>& arcs) const
{
  std::vector<char> node_closed(nodes_.size(), 0);
  std::vector<char> arc_closed(arcs_.size(), 0);
  for (NodeId n : nodes)
    if (n < nodes_.size())
      node_closed[n] = 1;
  for (ArcId a : arcs)
    if (a < arcs_.size())
      arc_closed[a] = 1;
  const auto shut = [&](ArcId a) { return arc_closed[a] || node_closed[arcs_[a].from] || node_closed[arcs_[a].to]; };
  LaneGraph copy = *this;
  for (auto* adjacency : {&copy.out_, &copy.in_})
    for (std::vector<ArcId>& list : *adjacency)
      list.erase(std::remove_if(list.begin(), list.end(), shut), list.end());
  return copy;
}

GraphPath LaneGraph::shortestPathAvoiding(NodeId from, NodeId to, const std::vector<char>& nodes_avoided,
                                          const std::vector<char>& arcs_avoided) const
{
  if (from >= nodes_.size() || to >= nodes_.size())
    throw std::out_of_range("LaneGraph::shortestPathAvoiding: unknown node");
  if (nodes_avoided.size() != nodes_.size() || arcs_avoided.size() != arcs_.size())
    throw std::invalid_argument("LaneGraph::shortestPathAvoiding: masks must have one entry per node and per arc");
  SearchScratch s(nodes_.size(), arcs_.size());
  s.node_blocked = nodes_avoided;
  s.node_blocked[from] = 0;
  s.arc_blocked = arcs_avoided;
  if (!search(out_, arcs_, from, to, nullptr, s))
    return {};
  return extractPath(arcs_, from, to, s);
}

std::vector<double> LaneGraph::distancesFrom(NodeId from) const
{
  if (from >= nodes_.size())
    throw std::out_of_range("LaneGraph::distancesFrom: unknown node");
  SearchScratch s(nodes_.size(), arcs_.size());
  search(out_, arcs_, from, kNoNode, nullptr, s);
  return std::move(s.g);
}

std::vector<GraphPath> LaneGraph::kShortestPaths(NodeId from, NodeId to, std::size_t k) const
{
  if (from >= nodes_.size() || to >= nodes_.size())
    throw std::out_of_range("LaneGraph::kShortestPaths: unknown node");
  std::vector<GraphPath> result;
  if (k == 0)
    return result;

  SearchScratch s(nodes_.size(), arcs_.size());
  // Distances to `to` on the unblocked graph never exceed those with nodes/arcs removed, so they
  // are a consistent A* heuristic for every spur search; that keeps spur searches near the path.
  search(in_, arcs_, to, kNoNode, nullptr, s);
  const std::vector<double> to_target = s.g;
  std::fill(s.g.begin(), s.g.end(), kInf);
  std::fill(s.pred.begin(), s.pred.end(), kNoArc);
  s.touched.clear();

  if (!search(out_, arcs_, from, to, &to_target, s))
    return result;
  result.push_back(extractPath(arcs_, from, to, s));

  std::vector<GraphPath> candidates;
  std::set<std::vector<ArcId>> seen;
  seen.insert(result.front().arcs);
  std::vector<ArcId> blocked_arcs;

  while (result.size() < k)
  {
    const GraphPath& last = result.back();
    for (std::size_t i = 0; i + 1 < last.nodes.size(); ++i)
    {
      const NodeId spur = last.nodes[i];
      // Root nodes before the spur are blocked so that the spur path keeps the result loopless.
      if (i > 0)
        s.node_blocked[last.nodes[i - 1]] = 1;
      for (const GraphPath& p : result)
      {
        if (p.arcs.size() > i &&
            std::equal(last.arcs.begin(), last.arcs.begin() + static_cast<std::ptrdiff_t>(i), p.arcs.begin()))
        {
          s.arc_blocked[p.arcs[i]] = 1;
          blocked_arcs.push_back(p.arcs[i]);
        }
      }
      if (search(out_, arcs_, spur, to, &to_target, s))
      {
        GraphPath spur_path = extractPath(arcs_, spur, to, s);
        GraphPath total;
        total.arcs.assign(last.arcs.begin(), last.arcs.begin() + static_cast<std::ptrdiff_t>(i));
        total.arcs.insert(total.arcs.end(), spur_path.arcs.begin(), spur_path.arcs.end());
        if (seen.insert(total.arcs).second)
        {
          total.nodes.assign(last.nodes.begin(), last.nodes.begin() + static_cast<std::ptrdiff_t>(i));
          total.nodes.insert(total.nodes.end(), spur_path.nodes.begin(), spur_path.nodes.end());
          total.length = 0.0;
          for (ArcId a : total.arcs)
            total.length += arcs_[a].length;
          candidates.push_back(std::move(total));
        }
      }
      for (ArcId a : blocked_arcs)
        s.arc_blocked[a] = 0;
      blocked_arcs.clear();
    }
    for (std::size_t i = 0; i + 1 < last.nodes.size(); ++i)
      s.node_blocked[last.nodes[i]] = 0;

    if (candidates.empty())
      break;
    const auto best = std::min_element(candidates.begin(), candidates.end(), candidateLess);
    GraphPath next = std::move(*best);
    *best = std::move(candidates.back());
    candidates.pop_back();
    result.push_back(std::move(next));
  }
  return result;
}

}  // namespace map_processing
