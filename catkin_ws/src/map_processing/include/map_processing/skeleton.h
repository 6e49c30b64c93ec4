#pragma once
/// Medial-axis skeleton of a binary raster and its tracing into a pixel graph: the raw
/// material of generated lanes.
#include <cstdint>
#include <vector>

namespace map_processing
{
/// Thins a binary image (row-major, width * height, non-zero = foreground) to an 8-connected
/// skeleton one pixel wide, keeping its topology: Zhang-Suen thinning, run on a work list of
/// boundary pixels so the cost follows the foreground's area rather than width x height x
/// iterations, followed by removal of the staircase pixels Zhang-Suen leaves on diagonals.
/// Pixels on the image border are treated as background.
/// @return 1 for skeleton pixels, 0 elsewhere.
std::vector<std::uint8_t> thinSkeleton(std::vector<std::uint8_t> image, int width, int height);

/// A skeleton traced into nodes (junction clusters, endpoints) and the pixel chains between them.
/// Pixels are indices j * width + i.
struct SkeletonGraph
{
  struct Node
  {
    std::vector<int> pixels;  ///< the cluster: one pixel for endpoints, several for junctions
    int representative = 0;   ///< the pixel standing for the node (highest priority in the cluster)
  };
  struct Edge
  {
    int from = 0;             ///< node index
    int to = 0;               ///< node index (== from for a loop)
    std::vector<int> pixels;  ///< from the representative of `from` to that of `to`, consecutive pixels 8-adjacent
  };
  std::vector<Node> nodes;
  std::vector<Edge> edges;
};

/// Traces a skeleton (as thinSkeleton() returns). Pixels with other than two skeleton neighbours
/// are nodes; 8-connected pixels with three or more neighbours form one junction cluster; a
/// closed loop without any node gets one node on it. Every skeleton pixel ends up on an edge or
/// in a node. priority (same layout, e.g. clearance) picks each cluster's representative.
SkeletonGraph traceSkeleton(const std::vector<std::uint8_t>& skeleton, int width, int height,
                            const std::vector<float>& priority);

}  // namespace map_processing
