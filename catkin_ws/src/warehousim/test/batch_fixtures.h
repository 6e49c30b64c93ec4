#pragma once
// What the batch and lifelong run tests share: vmac2011's lane graph, and the monitor's verdict.
#include <gtest/gtest.h>
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <string>

#include "warehousim/batch_run.h"

#ifndef WAREHOUSIM_MAPS
#define WAREHOUSIM_MAPS "maps"
#endif

namespace warehousim
{
inline const map_processing::LaneGraph& vmac2011()
{
  static const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(WAREHOUSIM_MAPS) + "/vmac2011.mif"), map_processing::GraphParams());
  return graph;
}

/// Nothing the monitor objects to: no deadlock, collision, loading-order violation or lost pallet, no finding.
inline void expectNothingAmiss(const RunResult& result)
{
  EXPECT_EQ(result.metrics.deadlocks, 0);
  EXPECT_EQ(result.metrics.collisions, 0);
  EXPECT_EQ(result.metrics.order_violations, 0);
  EXPECT_EQ(result.metrics.lost_or_duplicated, 0);
  for (const std::string& line : result.report)
    ADD_FAILURE() << line;
}

}  // namespace warehousim
