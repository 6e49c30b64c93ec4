#include "map_processing/lane_extraction.h"

#include <cstdint>
#include <vector>

#include "map_processing/network_cleanup.h"
#include "map_processing/skeleton.h"

namespace map_processing
{
LaneNetwork extractLanes(const ClearanceGrid& grid, const GraphParams& params,
                         const std::vector<std::uint8_t>& excluded)
{
  const double clearance = params.clearance();
  const double merge_distance = params.mergeDistance();
  // Loops shorter than this are artefacts of wide crossings or of merging, not a way round
  // an obstacle: a vehicle-sized pillar already gives a loop of 2 pi clearance ~ 2.6 m.
  const double min_loop_length = 3.0 * merge_distance;

  const std::vector<float>& cells = grid.clearanceData();
  const float inner = static_cast<float>(clearance + grid.resolution());
  std::vector<std::uint8_t> free_space(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c)
    free_space[c] = cells[c] >= inner && (excluded.empty() || excluded[c] == 0);
  const std::vector<std::uint8_t> skeleton = thinSkeleton(std::move(free_space), grid.width(), grid.height());
  const SkeletonGraph traced = traceSkeleton(skeleton, grid.width(), grid.height(), cells);

  LaneNetwork net;
  auto centre = [&grid](int pixel) { return grid.cellCenter(pixel % grid.width(), pixel / grid.width()); };
  for (const SkeletonGraph::Node& node : traced.nodes)
    net.addNode(centre(node.representative));
  for (const SkeletonGraph::Edge& edge : traced.edges)
  {
    Polyline points;
    points.reserve(edge.pixels.size());
    for (int pixel : edge.pixels)
      points.push_back(centre(pixel));
    if (points.size() < 2)
      continue;  // a loop of one pixel
    net.addEdge(edge.from, edge.to, std::move(points));
  }

  dropShortLoops(net, min_loop_length);
  pruneShortSpurs(net, params.min_spur_length);
  simplifyEdges(net, grid, params.simplify_tolerance, clearance, 0.5 * merge_distance);
  mergeCloseNodes(net, grid, merge_distance, clearance, min_loop_length);
  // Merging can turn a short branch into a spur of its own; the pruning suppresses too.
  dropShortLoops(net, min_loop_length);
  pruneShortSpurs(net, params.min_spur_length);
  simplifyEdges(net, grid, params.simplify_tolerance, clearance, 0.5 * merge_distance);
  return net;
}

}  // namespace map_processing
