/// Times LaneGraph::shortestPath and kShortestPaths(k = 5) on seeded random-length grid graphs.
/// Prints one line per graph size; it reports and never fails on time.
#include "map_processing/lane_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using map_processing::LaneGraph;
using map_processing::NodeId;
using map_processing::Point2;

/// rows x cols grid with 1 m spacing; each arc bends through a random offset midpoint so lengths
/// vary (about 1 to 1.4 m) and ties between routes are rare, as in a real floor plan.
LaneGraph makeRandomGrid(int rows, int cols, std::mt19937& rng)
{
  std::uniform_real_distribution<double> bend(0.0, 0.5);
  LaneGraph g;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      g.addNode({static_cast<double>(c), static_cast<double>(r)});
  auto connect = [&](NodeId a, NodeId b)
  {
    const Point2 pa = g.node(a).position;
    const Point2 pb = g.node(b).position;
    const Point2 d = pb - pa;
    const Point2 mid = 0.5 * (pa + pb) + bend(rng) * Point2{-d.y, d.x};
    g.addArc(a, b, {pa, mid, pb}, 1, false);
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      const NodeId n = static_cast<NodeId>(r * cols + c);
      if (c + 1 < cols)
        connect(n, n + 1);
      if (r + 1 < rows)
        connect(n, n + static_cast<NodeId>(cols));
    }
  return g;
}

double percentile(std::vector<double> samples, double q)
{
  std::sort(samples.begin(), samples.end());
  const std::size_t i = std::min(samples.size() - 1, static_cast<std::size_t>(q * static_cast<double>(samples.size())));
  return samples[i];
}

template <typename F>
double timeMicros(F&& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  const auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(end - start).count();
}

}  // namespace

int main()
{
  const int queries = 200;
  const std::size_t k = 5;
  const std::vector<std::pair<int, int>> sizes{{10, 10}, {25, 40}, {100, 100}};
  std::mt19937 rng(20240611);
  for (const auto& [rows, cols] : sizes)
  {
    const LaneGraph g = makeRandomGrid(rows, cols, rng);
    std::uniform_int_distribution<NodeId> pick(0, static_cast<NodeId>(g.nodes().size() - 1));
    std::vector<double> dijkstra_us;
    std::vector<double> yen_us;
    std::size_t found = 0;
    for (int q = 0; q < queries; ++q)
    {
      const NodeId from = pick(rng);
      NodeId to = pick(rng);
      while (to == from)
        to = pick(rng);
      dijkstra_us.push_back(timeMicros([&] { found += g.shortestPath(from, to).empty() ? 0 : 1; }));
      yen_us.push_back(timeMicros([&] { found += g.kShortestPaths(from, to, k).size(); }));
    }
    std::printf(
      "graph nodes=%zu arcs=%zu dijkstra_median_us=%.1f dijkstra_p99_us=%.1f yen5_median_us=%.1f "
      "yen5_p99_us=%.1f paths_found=%zu\n",
      g.nodes().size(), g.arcs().size(), percentile(dijkstra_us, 0.5), percentile(dijkstra_us, 0.99),
      percentile(yen_us, 0.5), percentile(yen_us, 0.99), found);
  }
  return 0;
}
