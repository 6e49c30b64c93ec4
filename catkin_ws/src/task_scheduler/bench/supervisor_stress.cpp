// Soak test of the supervisor: random mission sets (test/mission_stress.h) on the VMAC 2011 map and on generated
// grids and rings, both safety tests, some with faults. Prints totals; exits 1 on any deadlock or broken
// invariant. Usage: supervisor_stress [mission sets, default 10000] [seed, default 1]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "mission_stress.h"

#ifndef TASK_SCHEDULER_MAPS
#define TASK_SCHEDULER_MAPS "/work/main/maps"
#endif

int main(int argc, char** argv)
{
  using namespace task_scheduler;
  const std::size_t sets = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
  const auto seed = static_cast<std::uint32_t>(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1);

  const map_processing::LaneGraph graph = map_processing::buildLaneGraph(
    map_processing::readFloorplan(std::string(TASK_SCHEDULER_MAPS) + "/vmac2011.mif"), map_processing::GraphParams());
  const ResourceModel model(graph, testing::kVehicleLength, testing::kVehicleGap);
  testing::StressLayout layout;
  layout.model = &model;
  layout.docks = graph.stations(map_processing::NodeKind::Dock);
  layout.inputs = graph.stations(map_processing::NodeKind::Loading);
  layout.outputs = graph.stations(map_processing::NodeKind::Unloading);

  testing::StressStats on_map, generated;
  testing::runLayoutSets(layout, layout.docks.size(), sets * 2 / 5, seed, on_map);
  testing::runGeneratedSets(sets - sets * 2 / 5, seed + 1, generated);
  std::printf("%s\n%s\n", testing::summary("vmac2011", on_map).c_str(),
              testing::summary("grids_and_rings", generated).c_str());
  bool ok = true;
  for (const auto* s : {&on_map, &generated})
    if (s->deadlocks != 0 || s->invariant_breaks != 0)
    {
      std::printf("FAILED: %s\n", s->first_failure.c_str());
      ok = false;
    }
  return ok ? 0 : 1;
}
