#pragma once
/// A small warehouse for the tests: a dock, a crossing, two loading stations and one truck.
///
///   Loading-B(4) --2-- Dock-1(0) --2-- X(1) --2-- Truck-1(3)
///                                      |
///                                      2
///                                      |
///                                  Loading-A(2)
#include <map_processing/lane_graph.h>

#include "warehouse_status/status_events.h"

namespace warehouse_status
{
inline map_processing::LaneGraph testGraph()
{
  using map_processing::NodeKind;
  map_processing::LaneGraph g;
  g.addNode({0, 0}, NodeKind::Dock, "Dock-1");
  g.addNode({2, 0});
  g.addNode({2, 2}, NodeKind::Loading, "Loading-A", "A");
  g.addNode({4, 0}, NodeKind::Unloading, "Truck-1");
  g.addNode({0, 2}, NodeKind::Loading, "Loading-B", "B");
  g.addArc(0, 1, {{0, 0}, {2, 0}}, 1, false);
  g.addArc(1, 2, {{2, 0}, {2, 2}}, 1, false);
  g.addArc(1, 3, {{2, 0}, {4, 0}}, 2, false);
  g.addArc(0, 4, {{0, 0}, {0, 2}}, 1, false);
  return g;
}

/// Truck-1 takes an A (stop 2, loaded first, group 0) then a B (stop 1, group 1).
inline MissionProgress allPending()
{
  MissionProgress p;
  p.pending = 2;
  p.assignable = 1;
  p.missions_pending = {{0, "A", "Truck-1", 2, 0}, {1, "B", "Truck-1", 1, 1}};
  return p;
}

inline VehicleReport at(const std::string& vehicle, std::uint32_t node, VehicleMode mode, double idle_s = 0.0,
                        double waiting_s = 0.0)
{
  VehicleReport r;
  r.vehicle = vehicle;
  r.last_node = node;
  r.mode = mode;
  r.idle_s = idle_s;
  r.waiting_s = waiting_s;
  return r;
}

inline PalletReport pallet(PalletKind kind, long mission, const std::string& vehicle)
{
  PalletReport e;
  e.kind = kind;
  e.mission_id = mission;
  e.vehicle = vehicle;
  return e;
}

}  // namespace warehouse_status
