#pragma once
/// Where a vehicle drives for each stage of its route: the polylines behind the supervisor's stages,
/// and the points on an arc where it leaves a node's zone and where it queues for the next node.
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/resource_model.h"

namespace task_scheduler
{
/// The geometry of one route stage.
struct StageGeometry
{
  Stage stage;
  map_processing::NodeId entry = map_processing::kNoNode;  ///< node the stage is entered at
  map_processing::NodeId exit = map_processing::kNoNode;   ///< node it is left at
  map_processing::Polyline points;                         ///< entry to exit (one point for a single node)
  double length = 0.0;
  /// The lane nodes the stage passes, in order, with their arc length along points (a node stage
  /// has one; a cluster may have several, e.g. a station and its junction).
  std::vector<map_processing::NodeId> nodes;
  std::vector<double> node_s;
};

/// The stages of path (as ResourceModel::stages() makes them) with their polylines.
/// @throws std::invalid_argument as ResourceModel::stages()
std::vector<StageGeometry> routeGeometry(const ResourceModel& model, const map_processing::GraphPath& path);

/// The part of a polyline between arc lengths from and to (clamped to [0, length]).
map_processing::Polyline slice(const map_processing::Polyline& line, double from, double to);

/// Vehicle zones along arcs: a vehicle centred at least zone() from a node's centre is clear of any
/// vehicle on that node, whatever their headings; queued vehicles stand spacing() apart.
struct ArcSpacing
{
  double vehicle_length = 0.762;
  double gap = 0.3;
  double zone() const { return vehicle_length + gap; }
  double spacing() const { return vehicle_length + gap; }
  /// Where the vehicle k-th in an arc's queue (0 = front) waits for the next node, on an arc of
  /// length; never closer to the arc's start than zone().
  double holdPoint(double length, std::size_t k) const;
  /// How many vehicles can queue on an arc of length without one covering either end's zone.
  std::size_t slots(double length) const;
};

/// A copy of graph whose arc capacities never exceed what fits between the node zones, so that
/// the supervisor's counts are also room on the floor.
map_processing::LaneGraph withPhysicalCapacities(const map_processing::LaneGraph& graph, const ArcSpacing& spacing);

}  // namespace task_scheduler
