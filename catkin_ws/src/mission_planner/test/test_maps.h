#pragma once
// The bundled map and scenarios, for the planner tests.
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <string>

#include "mission_planner/mission.h"

#ifndef MISSION_PLANNER_ORDERS
#define MISSION_PLANNER_ORDERS "orders"
#endif
#ifndef MISSION_PLANNER_MAPS
#define MISSION_PLANNER_MAPS "maps"
#endif

namespace mission_planner
{
/// vmac2011's lane graph, built once per test binary: the paper's single-lane network, which the
/// planner tests' expectations (the cost matrix C0, rounds of its round-based runs) come from.
inline const map_processing::LaneGraph& vmac2011()
{
  static const map_processing::LaneGraph graph = []
  {
    map_processing::GraphParams params;
    params.useSingleLanes();
    return map_processing::buildLaneGraph(
      map_processing::readFloorplan(std::string(MISSION_PLANNER_MAPS) + "/vmac2011.mif"), params);
  }();
  return graph;
}

inline MissionPlan scenarioPlan(const std::string& name)
{
  return makeMissions(readScenario(std::string(MISSION_PLANNER_ORDERS) + "/" + name));
}

}  // namespace mission_planner
