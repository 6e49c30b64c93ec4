#pragma once
/// pibt2's warehouse (maps/mapf: a MovingAI map and its task marks) as a lane graph, for the MAPD benchmarks.
#include <map_processing/lane_builder.h>
#include <map_processing/movingai.h>

#include <fstream>
#include <sstream>
#include <string>

#ifndef WAREHOUSIM_MAPS
#define WAREHOUSIM_MAPS "maps"
#endif

namespace warehousim
{
inline std::string readText(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// At cell_m metres a cell (map_tool --movingai's floorplan, built as any floorplan is).
inline map_processing::LaneGraph pibt2Warehouse(double cell_m)
{
  const std::string dir = WAREHOUSIM_MAPS "/mapf/";
  const map_processing::GridMap map = map_processing::readMovingAiMap(readText(dir + "warehouse.map"), "warehouse.map");
  const map_processing::GridFloorplan plan = map_processing::gridFloorplan(
    map, map_processing::readTaskMarks(readText(dir + "warehouse.map.pd"), "warehouse.map.pd", map), cell_m);
  return map_processing::buildLaneGraph(map_processing::toFloorplan(plan, "pibt2_warehouse"),
                                        map_processing::GraphParams());
}

}  // namespace warehousim
