#pragma once
/// Drawing a floorplan with its lane graph to PNG: what a person looks at first.
#include <string>

#include "map_processing/floorplan.h"
#include "map_processing/lane_graph.h"

namespace map_processing
{
/// Draws the floor, walls and obstacles, the lanes (width by capacity, arrows on one-way arcs),
/// the nodes and the labelled stations. pixels_per_metre scales the image.
/// @throws std::runtime_error naming the file if it cannot be written.
void renderPng(const Floorplan& plan, const LaneGraph& graph, const std::string& path, double pixels_per_metre = 20.0);

}  // namespace map_processing
