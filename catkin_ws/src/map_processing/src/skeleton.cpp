#include "map_processing/skeleton.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <unordered_map>

namespace map_processing
{
namespace
{
/// Index offsets of the 8 neighbours, clockwise from north (row + 1): N, NE, E, SE, S, SW, W, NW.
/// Even entries are the 4-neighbours.
std::array<int, 8> neighbourOffsets(int width)
{
  return {width, width + 1, 1, -width + 1, -width, -width - 1, -1, width - 1};
}

/// Copy of image with the border pixels cleared, so that neighbour offsets never leave the image.
std::vector<std::uint8_t> withClearBorder(std::vector<std::uint8_t> image, int width, int height)
{
  for (int i = 0; i < width; ++i)
  {
    image[i] = 0;
    image[static_cast<std::size_t>(height - 1) * width + i] = 0;
  }
  for (int j = 0; j < height; ++j)
  {
    image[static_cast<std::size_t>(j) * width] = 0;
    image[static_cast<std::size_t>(j) * width + width - 1] = 0;
  }
  for (std::uint8_t& pixel : image)
    pixel = pixel ? 1 : 0;
  return image;
}

struct Ring
{
  std::array<int, 8> p;  ///< neighbour values, clockwise from north
  int count = 0;         ///< foreground neighbours
};

Ring ringOf(const std::vector<std::uint8_t>& image, int index, const std::array<int, 8>& offsets)
{
  Ring ring;
  for (int d = 0; d < 8; ++d)
  {
    ring.p[d] = image[index + offsets[d]];
    ring.count += ring.p[d];
  }
  return ring;
}

/// Zhang-Suen deletion test for one sub-iteration (0 or 1).
bool zhangSuenDeletable(const Ring& r, int sub_iteration)
{
  if (r.count < 2 || r.count > 6)
    return false;
  int transitions = 0;
  for (int d = 0; d < 8; ++d)
    transitions += (r.p[d] == 0 && r.p[(d + 1) % 8] == 1);
  if (transitions != 1)
    return false;
  const auto& p = r.p;  // p[0] = P2 (N), p[2] = P4 (E), p[4] = P6 (S), p[6] = P8 (W)
  if (sub_iteration == 0)
    return p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0;
  return p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0;
}

/// Yokoi's 8-connectivity number: 1 exactly when deleting the pixel changes no topology
/// (foreground 8-connectivity, background 4-connectivity).
int connectivityNumber(const Ring& r)
{
  int n = 0;
  for (int k = 0; k < 8; k += 2)
  {
    const int a = 1 - r.p[k];
    const int b = 1 - r.p[k + 1];
    const int c = 1 - r.p[(k + 2) % 8];
    n += a - a * b * c;
  }
  return n;
}

}  // namespace

std::vector<std::uint8_t> thinSkeleton(std::vector<std::uint8_t> input, int width, int height)
{
  if (width < 3 || height < 3)
    return std::vector<std::uint8_t>(input.size(), 0);
  std::vector<std::uint8_t> image = withClearBorder(std::move(input), width, height);
  const std::array<int, 8> offsets = neighbourOffsets(width);
  const std::size_t n = image.size();

  // Work list: foreground pixels touching the background. Interior pixels have 8 neighbours
  // and cannot be deleted until a neighbour is, at which point they join the list.
  std::vector<int> candidates;
  std::vector<std::uint8_t> listed(n, 0);
  for (int j = 1; j + 1 < height; ++j)
    for (int i = 1; i + 1 < width; ++i)
    {
      const int index = j * width + i;
      if (image[index] && ringOf(image, index, offsets).count < 8)
      {
        candidates.push_back(index);
        listed[index] = 1;
      }
    }

  std::vector<int> deleted;
  std::vector<int> next;
  int idle_sub_iterations = 0;
  for (int sub = 0; idle_sub_iterations < 2; sub = 1 - sub)
  {
    // Decide on the image as it was at the start of the sub-iteration, then delete: the
    // parallel form of the algorithm, whose symmetry keeps the skeleton centred.
    deleted.clear();
    for (int index : candidates)
      if (zhangSuenDeletable(ringOf(image, index, offsets), sub))
        deleted.push_back(index);
    for (int index : deleted)
      image[index] = 0;
    idle_sub_iterations = deleted.empty() ? idle_sub_iterations + 1 : 0;

    next.clear();
    for (int index : candidates)
    {
      if (image[index])
        next.push_back(index);
      else
        listed[index] = 0;
    }
    for (int index : deleted)
      for (int offset : offsets)
      {
        const int neighbour = index + offset;
        if (image[neighbour] && !listed[neighbour])
        {
          listed[neighbour] = 1;
          next.push_back(neighbour);
        }
      }
    candidates.swap(next);
  }

  // Zhang-Suen leaves 4-connected staircases on diagonals, whose corner pixels would look like
  // junctions (three neighbours). Such a corner is simple and its two orthogonal neighbours are
  // 8-adjacent anyway, so it goes; sequential deletion keeps the topology.
  bool changed = true;
  while (changed)
  {
    changed = false;
    for (int index : candidates)
    {
      if (!image[index])
        continue;
      const Ring r = ringOf(image, index, offsets);
      const bool corner = (r.p[0] && r.p[2]) || (r.p[2] && r.p[4]) || (r.p[4] && r.p[6]) || (r.p[6] && r.p[0]);
      if (r.count >= 2 && corner && connectivityNumber(r) == 1)
      {
        image[index] = 0;
        changed = true;
      }
    }
  }
  return image;
}

SkeletonGraph traceSkeleton(const std::vector<std::uint8_t>& input, int width, int height,
                            const std::vector<float>& priority)
{
  SkeletonGraph graph;
  if (width < 3 || height < 3)
    return graph;
  const std::vector<std::uint8_t> skeleton = withClearBorder(input, width, height);
  const std::array<int, 8> offsets = neighbourOffsets(width);
  const int n = static_cast<int>(skeleton.size());

  std::vector<int> pixels;
  std::vector<std::uint8_t> count(n, 0);
  for (int index = 0; index < n; ++index)
    if (skeleton[index])
    {
      pixels.push_back(index);
      count[index] = static_cast<std::uint8_t>(ringOf(skeleton, index, offsets).count);
    }

  std::vector<int> node_of(n, -1);
  auto newNode = [&](std::vector<int> members)
  {
    SkeletonGraph::Node node;
    node.representative = members.front();
    for (int m : members)
    {
      if (priority[m] > priority[node.representative])
        node.representative = m;
      node_of[m] = static_cast<int>(graph.nodes.size());
    }
    node.pixels = std::move(members);
    graph.nodes.push_back(std::move(node));
  };

  // Junction clusters: 8-connected pixels with three or more neighbours are one crossing.
  for (int index : pixels)
  {
    if (node_of[index] >= 0 || count[index] == 2)
      continue;
    if (count[index] < 2)
    {
      newNode({index});
      continue;
    }
    std::vector<int> members{index};
    node_of[index] = static_cast<int>(graph.nodes.size());
    for (std::size_t k = 0; k < members.size(); ++k)
      for (int offset : offsets)
      {
        const int neighbour = members[k] + offset;
        if (skeleton[neighbour] && count[neighbour] > 2 && node_of[neighbour] < 0)
        {
          node_of[neighbour] = node_of[index];
          members.push_back(neighbour);
        }
      }
    newNode(std::move(members));
  }

  // Path inside one cluster between two of its pixels (breadth first; clusters are small).
  auto clusterPath = [&](int node, int from, int to)
  {
    std::vector<int> path{from};
    if (from == to)
      return path;
    std::unordered_map<int, int> parent{{from, from}};
    std::deque<int> queue{from};
    while (!queue.empty() && !parent.count(to))
    {
      const int u = queue.front();
      queue.pop_front();
      for (int offset : offsets)
      {
        const int v = u + offset;
        if (node_of[v] == node && !parent.count(v))
        {
          parent[v] = u;
          queue.push_back(v);
        }
      }
    }
    path.clear();
    for (int v = to; v != from; v = parent.at(v))
      path.push_back(v);
    path.push_back(from);
    std::reverse(path.begin(), path.end());
    return path;
  };

  auto direction = [&](int from, int to)
  {
    for (int d = 0; d < 8; ++d)
      if (from + offsets[d] == to)
        return d;
    return 0;
  };

  std::vector<std::uint8_t> on_chain(n, 0);
  std::vector<std::uint8_t> used_direction(n, 0);  // bit d: the edge leaving this node pixel towards d is traced
  auto traceFrom = [&](int node)
  {
    // Copy: tracing may not add pixels to this node, but the vector must not be aliased either.
    const std::vector<int> members = graph.nodes[node].pixels;
    for (int start : members)
      for (int d = 0; d < 8; ++d)
      {
        const int first = start + offsets[d];
        if (!skeleton[first] || node_of[first] == node || (used_direction[start] >> d & 1) || on_chain[first])
          continue;
        std::vector<int> chain{start};
        int previous = start;
        int current = first;
        while (node_of[current] < 0)
        {
          on_chain[current] = 1;
          chain.push_back(current);
          int following = -1;
          for (int offset : offsets)
          {
            const int candidate = current + offset;
            if (skeleton[candidate] && candidate != previous)
            {
              following = candidate;
              break;
            }
          }
          previous = current;
          current = following;
        }
        chain.push_back(current);
        used_direction[start] |= static_cast<std::uint8_t>(1u << d);
        used_direction[current] |= static_cast<std::uint8_t>(1u << direction(current, chain[chain.size() - 2]));

        SkeletonGraph::Edge edge;
        edge.from = node;
        edge.to = node_of[current];
        edge.pixels = clusterPath(node, graph.nodes[node].representative, start);
        edge.pixels.insert(edge.pixels.end(), chain.begin() + 1, chain.end() - 1);
        const std::vector<int> tail = clusterPath(edge.to, current, graph.nodes[edge.to].representative);
        edge.pixels.insert(edge.pixels.end(), tail.begin(), tail.end());
        graph.edges.push_back(std::move(edge));
      }
  };

  for (std::size_t node = 0; node < graph.nodes.size(); ++node)
    traceFrom(static_cast<int>(node));
  // Whatever is left are loops without any junction (a ring aisle around one obstacle):
  // one of their pixels becomes a node, traced round back to itself.
  for (int index : pixels)
    if (node_of[index] < 0 && !on_chain[index])
    {
      newNode({index});
      traceFrom(node_of[index]);
    }
  return graph;
}

}  // namespace map_processing
