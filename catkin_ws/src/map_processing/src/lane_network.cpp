#include "map_processing/lane_network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
/// Points closer than this are one point.
constexpr double kSamePoint = 1e-9;

void append(Polyline& line, Point2 p)
{
  if (line.empty() || distance(line.back(), p) > kSamePoint)
    line.push_back(p);
}

}  // namespace

int LaneNetwork::addNode(Point2 position)
{
  NetNode node;
  node.position = position;
  nodes_.push_back(std::move(node));
  return static_cast<int>(nodes_.size()) - 1;
}

int LaneNetwork::addEdge(int a, int b, Polyline points, bool approach)
{
  if (!nodes_.at(a).alive || !nodes_.at(b).alive)
    throw std::logic_error("LaneNetwork::addEdge: dead node");
  if (points.size() < 2)
    points = {nodes_[a].position, nodes_[b].position};
  // Exact endpoints: LaneGraph insists on them, and merging moves nodes.
  points.front() = nodes_[a].position;
  points.back() = nodes_[b].position;
  NetEdge edge;
  edge.a = a;
  edge.b = b;
  edge.points = std::move(points);
  edge.approach = approach;
  edges_.push_back(std::move(edge));
  const int id = static_cast<int>(edges_.size()) - 1;
  nodes_[a].edges.push_back(id);
  nodes_[b].edges.push_back(id);
  return id;
}

void LaneNetwork::detach(int n, int e)
{
  std::vector<int>& list = nodes_[n].edges;
  list.erase(std::remove(list.begin(), list.end(), e), list.end());
}

void LaneNetwork::removeEdge(int e)
{
  NetEdge& edge = edges_.at(e);
  if (!edge.alive)
    return;
  edge.alive = false;
  detach(edge.a, e);
  detach(edge.b, e);
}

void LaneNetwork::removeNode(int n)
{
  const std::vector<int> incident = nodes_.at(n).edges;
  for (int e : incident)
    removeEdge(e);
  nodes_[n].alive = false;
}

void LaneNetwork::moveNode(int n, Point2 position)
{
  nodes_.at(n).position = position;
  for (int e : nodes_[n].edges)
  {
    if (edges_[e].a == n)
      edges_[e].points.front() = position;
    if (edges_[e].b == n)
      edges_[e].points.back() = position;
  }
}

int LaneNetwork::otherEnd(int e, int n) const
{
  const NetEdge& edge = edges_.at(e);
  return edge.a == n ? edge.b : edge.a;
}

Polyline LaneNetwork::pointsFrom(int e, int n) const
{
  const NetEdge& edge = edges_.at(e);
  Polyline points = edge.points;
  if (edge.a != n)
    std::reverse(points.begin(), points.end());
  return points;
}

int LaneNetwork::splitEdge(int e, std::size_t segment, Point2 q, int at)
{
  const NetEdge original = edges_.at(e);
  if (segment + 1 >= original.points.size())
    throw std::logic_error("LaneNetwork::splitEdge: no such segment");
  if (at < 0)
    at = addNode(q);
  const Point2 p = nodes_[at].position;
  Polyline first(original.points.begin(), original.points.begin() + segment + 1);
  append(first, p);
  Polyline second{p};
  for (std::size_t k = segment + 1; k < original.points.size(); ++k)
    append(second, original.points[k]);
  removeEdge(e);
  edges_[addEdge(original.a, at, std::move(first), original.approach)].oneway = original.oneway;
  edges_[addEdge(at, original.b, std::move(second), original.approach)].oneway = original.oneway;
  return at;
}

bool LaneNetwork::suppressNode(int n, bool allow_loop)
{
  const NetNode& node = nodes_.at(n);
  if (!node.alive || node.kind != NodeKind::Intersection || node.edges.size() != 2 || node.edges[0] == node.edges[1])
    return false;
  const int e1 = node.edges[0];
  const int e2 = node.edges[1];
  const int o1 = otherEnd(e1, n);
  const int o2 = otherEnd(e2, n);
  if (o1 == o2 && !allow_loop)
    return false;
  if (edges_[e1].oneway || edges_[e2].oneway)
    return false;  // joining one-way lanes would have to keep their directions consistent: not needed
  Polyline points = pointsFrom(e1, n);
  std::reverse(points.begin(), points.end());
  const Polyline rest = pointsFrom(e2, n);
  for (std::size_t k = 1; k < rest.size(); ++k)
    append(points, rest[k]);
  const bool approach = edges_[e1].approach && edges_[e2].approach;
  removeNode(n);
  addEdge(o1, o2, std::move(points), approach);
  return true;
}

std::vector<int> LaneNetwork::componentLabels(int* count) const
{
  std::vector<int> label(nodes_.size(), -1);
  int next = 0;
  std::vector<int> stack;
  for (std::size_t start = 0; start < nodes_.size(); ++start)
  {
    if (!nodes_[start].alive || label[start] >= 0)
      continue;
    label[start] = next;
    stack.assign(1, static_cast<int>(start));
    while (!stack.empty())
    {
      const int u = stack.back();
      stack.pop_back();
      for (int e : nodes_[u].edges)
      {
        const int v = otherEnd(e, u);
        if (label[v] < 0)
        {
          label[v] = next;
          stack.push_back(v);
        }
      }
    }
    ++next;
  }
  if (count)
    *count = next;
  return label;
}

bool LaneNetwork::crosses(const Polyline& line, int except) const
{
  if (line.size() < 2)
    return false;
  // Bounding boxes first: on a large hall nearly every edge is far from the line.
  const auto box = [](const Polyline& points, double out[4])
  {
    out[0] = out[2] = points.front().x;
    out[1] = out[3] = points.front().y;
    for (const Point2& p : points)
    {
      out[0] = std::min(out[0], p.x);
      out[1] = std::min(out[1], p.y);
      out[2] = std::max(out[2], p.x);
      out[3] = std::max(out[3], p.y);
    }
  };
  double mine[4], theirs[4];
  box(line, mine);
  for (std::size_t e = 0; e < edges_.size(); ++e)
  {
    const NetEdge& other = edges_[e];
    if (!other.alive || static_cast<int>(e) == except || other.points.size() < 2)
      continue;
    box(other.points, theirs);
    if (theirs[0] > mine[2] || theirs[2] < mine[0] || theirs[1] > mine[3] || theirs[3] < mine[1])
      continue;
    for (std::size_t i = 1; i < line.size(); ++i)
      for (std::size_t j = 1; j < other.points.size(); ++j)
        if (segmentsCross(line[i - 1], line[i], other.points[j - 1], other.points[j]))
          return true;
  }
  return false;
}

LaneGraph LaneNetwork::toLaneGraph(const GraphParams& params) const
{
  std::vector<int> order;
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (nodes_[n].alive && nodes_[n].kind != NodeKind::Intersection)
      order.push_back(static_cast<int>(n));
  // Stations in file order: the i-th dock is where vehicle i starts.
  std::stable_sort(order.begin(), order.end(),
                   [this](int x, int y) { return nodes_[x].station_index < nodes_[y].station_index; });
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (nodes_[n].alive && nodes_[n].kind == NodeKind::Intersection)
      order.push_back(static_cast<int>(n));

  LaneGraph graph;
  graph.setFootprint(params.footprint());
  graph.setMotion(params.motion);
  std::vector<NodeId> id(nodes_.size(), kNoNode);
  for (int n : order)
  {
    const NetNode& node = nodes_[n];
    id[n] = graph.addNode(node.position, node.kind, node.name, node.pallet_type);
  }
  for (const NetEdge& edge : edges_)
  {
    if (!edge.alive)
      continue;
    if (edge.a == edge.b)
      throw std::logic_error("LaneNetwork::toLaneGraph: loop left at node " + std::to_string(edge.a));
    graph.addArc(id[edge.a], id[edge.b], edge.points, arcCapacity(polylineLength(edge.points), params), edge.oneway);
  }
  return graph;
}

std::uint32_t arcCapacity(double length, const GraphParams& params)
{
  const double slots = std::floor(length / (params.footprintLength() + params.vehicle_gap));
  if (!(slots >= 1.0))
    return 1;
  return slots > 4e9 ? 4000000000u : static_cast<std::uint32_t>(slots);
}

}  // namespace map_processing
