#pragma once
// What the TaskScheduler tests share: a small lane graph with its stations, and a listener that counts.
#include <string>

#include "map_processing/lane_graph.h"
#include "task_scheduler/task_scheduler.h"

namespace task_scheduler
{
namespace testing
{
struct CountingListener : SchedulerListener
{
  void onPicked(const std::string&, int, double) override { ++picked; }
  void onDelivered(const std::string&, int, double) override { ++delivered; }
  void onMissionFailed(const std::string&, int, const std::string&, double) override { ++failed; }
  void onStranded(const std::string&, int, const std::string&, double) override { ++stranded; }
  int picked = 0, delivered = 0, failed = 0, stranded = 0;
};

/// Dock - loading station - truck in a line, 8 m apart.
struct Line
{
  Line()
  {
    dock = graph.addNode({0, 0}, map_processing::NodeKind::Dock, "Dock-1");
    loading = graph.addNode({8, 0}, map_processing::NodeKind::Loading, "Loading-A", "A");
    truck = graph.addNode({16, 0}, map_processing::NodeKind::Unloading, "Truck-1");
    graph.addArc(dock, loading, {}, 1, false);
    graph.addArc(loading, truck, {}, 1, false);
  }
  map_processing::LaneGraph graph;
  map_processing::NodeId dock, loading, truck;
};

}  // namespace testing
}  // namespace task_scheduler
