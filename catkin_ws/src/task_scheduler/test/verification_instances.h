#pragma once
// The small instances the supervisors are verified on exhaustively (exhaustive_verification_test.cpp for the
// safety tests, tpg_verification_test.cpp for the plan graph): layouts, docks, and the tours vehicles drive.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "task_scheduler/resource_model.h"
#include "task_scheduler/route_geometry.h"
#include "test_graphs.h"

namespace task_scheduler
{
namespace testing
{
using map_processing::NodeId;
using map_processing::NodeKind;

using NamePath = std::vector<std::string>;

struct Instance
{
  std::string name;
  GraphBuilder builder;
  std::vector<std::string> docks;     ///< one vehicle per dock
  std::vector<std::string> stations;  ///< tours visit one station (or two, if two_station_tours)
  bool two_station_tours = false;
  std::vector<std::vector<NamePath>> fixed_tours;  ///< per vehicle, instead of generated tours
  std::size_t max_route_sets = 64;
  bool deadlocks_without_supervisor = true;
  /// Resources from the footprints (buildPhysicalModel) instead of merging by distance: endpoints' spurs, and
  /// stages from a junction straight into an endpoint.
  bool physical = false;
};

/// The resource model an instance is verified on.
struct InstanceModel
{
  PhysicalModel physical;
  std::unique_ptr<ResourceModel> by_distance;
  const ResourceModel& model() const { return physical.model ? *physical.model : *by_distance; }
};

inline InstanceModel modelOf(const Instance& instance)
{
  InstanceModel m;
  if (instance.physical)
    m.physical = buildPhysicalModel(instance.builder.graph(), ArcSpacing());
  else
    m.by_distance = std::make_unique<ResourceModel>(instance.builder.graph(), kVehicleLength, kVehicleGap);
  return m;
}

inline std::vector<NodeId> shortestTour(const map_processing::LaneGraph& graph, const std::vector<NodeId>& stops)
{
  std::vector<NodeId> nodes{stops.front()};
  for (std::size_t i = 0; i + 1 < stops.size(); ++i)
  {
    const map_processing::GraphPath leg = graph.shortestPath(stops[i], stops[i + 1]);
    EXPECT_FALSE(leg.empty());
    nodes.insert(nodes.end(), leg.nodes.begin() + 1, leg.nodes.end());
  }
  return nodes;
}

/// Every vehicle's tours: dock -> station -> dock for every station, and dock -> s -> t -> dock if asked.
inline std::vector<std::vector<std::vector<NodeId>>> tourOptions(const Instance& instance)
{
  const auto& b = instance.builder;
  std::vector<std::vector<std::vector<NodeId>>> options(instance.docks.size());
  for (std::size_t v = 0; v < instance.docks.size(); ++v)
  {
    if (!instance.fixed_tours.empty())
    {
      for (const NamePath& tour : instance.fixed_tours[v])
      {
        std::vector<NodeId> nodes;
        for (const auto& name : tour)
          nodes.push_back(b.id(name));
        options[v].push_back(nodes);
      }
      continue;
    }
    const NodeId dock = b.id(instance.docks[v]);
    for (const auto& s : instance.stations)
      options[v].push_back(shortestTour(b.graph(), {dock, b.id(s), dock}));
    if (instance.two_station_tours)
      for (const auto& s : instance.stations)
        for (const auto& t : instance.stations)
          if (s != t)
            options[v].push_back(shortestTour(b.graph(), {dock, b.id(s), b.id(t), dock}));
  }
  return options;
}

/// D0 - J0 - C - J1 - D1 single-lane corridor, stations S0 off J0 and S1 off J1; extra docks D2 (off J0) and D3
/// (off J1) for more vehicles.
inline Instance corridor(std::size_t vehicles, std::uint32_t corridor_capacity)
{
  Instance in;
  in.name = "corridor" + std::to_string(vehicles) + (corridor_capacity > 1 ? "_wide" : "");
  auto& b = in.builder;
  b.node("D0", 0, 0, NodeKind::Dock);
  b.node("J0", 2, 0);
  b.node("J1", 6, 0);
  b.node("D1", 8, 0, NodeKind::Dock);
  b.node("S0", 2, 2, NodeKind::Loading);
  b.node("S1", 6, 2, NodeKind::Loading);
  b.node("D2", 2, -2, NodeKind::Dock);
  b.node("D3", 6, -2, NodeKind::Dock);
  b.arc("D0", "J0");
  if (corridor_capacity > 1)
  {
    b.arc("J0", "J1", corridor_capacity);
  }
  else
  {
    b.node("C", 4, 0);
    b.arc("J0", "C");
    b.arc("C", "J1");
  }
  b.arc("J1", "D1");
  b.arc("J0", "S0");
  b.arc("J1", "S1");
  b.arc("J0", "D2");
  b.arc("J1", "D3");
  in.docks = {"D0", "D1", "D2", "D3"};
  in.docks.resize(vehicles);
  in.stations = {"S0", "S1"};
  in.two_station_tours = vehicles <= 3;
  in.max_route_sets = vehicles >= 4 ? 4 : vehicles == 3 ? 12 : 16;
  return in;
}

/// Two nodes joined by two one-way arcs, a ring of four capacity-1 resources, with two docks at each node:
/// four vehicles looping once or twice can fill it.
inline Instance ring2()
{
  Instance in;
  in.name = "ring2";
  auto& b = in.builder;
  b.node("n0", 0, 0);
  b.node("n1", 4, 0);
  b.curvedArc("n0", "n1", {2, 1.5}, 1, true);
  b.curvedArc("n1", "n0", {2, -1.5}, 1, true);
  b.node("A0", -1.5, 0.8, NodeKind::Dock);
  b.node("B0", -1.5, -0.8, NodeKind::Dock);
  b.node("A1", 5.5, 0.8, NodeKind::Dock);
  b.node("B1", 5.5, -0.8, NodeKind::Dock);
  for (const char* d : {"A0", "B0"})
    b.arc("n0", d);
  for (const char* d : {"A1", "B1"})
    b.arc("n1", d);
  in.docks = {"A0", "A1", "B0", "B1"};
  in.fixed_tours = {
    {{"A0", "n0", "n1", "n0", "A0"}, {"A0", "n0", "n1", "n0", "n1", "n0", "A0"}},
    {{"A1", "n1", "n0", "n1", "A1"}, {"A1", "n1", "n0", "n1", "n0", "n1", "A1"}},
    {{"B0", "n0", "n1", "n0", "B0"}, {"B0", "n0", "n1", "n0", "n1", "n0", "B0"}},
    {{"B1", "n1", "n0", "n1", "B1"}, {"B1", "n1", "n0", "n1", "n0", "n1", "B1"}},
  };
  in.max_route_sets = 8;
  return in;
}

/// A two-way triangle r0 r1 r2 with a dock outside and a station inside each corner.
inline Instance ring3()
{
  Instance in;
  in.name = "ring3";
  auto& b = in.builder;
  b.node("r0", 0, 0);
  b.node("r1", 4, 0);
  b.node("r2", 2, 3.46);
  b.arc("r0", "r1");
  b.arc("r1", "r2");
  b.arc("r2", "r0");
  b.node("D0", -1.3, -0.75, NodeKind::Dock);
  b.node("D1", 5.3, -0.75, NodeKind::Dock);
  b.node("D2", 2, 4.96, NodeKind::Dock);
  b.node("S0", 1.3, 0.75, NodeKind::Loading);
  b.node("S1", 2.7, 0.75, NodeKind::Loading);
  b.node("S2", 2, 1.96, NodeKind::Loading);
  b.arc("r0", "D0");
  b.arc("r1", "D1");
  b.arc("r2", "D2");
  b.arc("r0", "S0");
  b.arc("r1", "S1");
  b.arc("r2", "S2");
  in.docks = {"D0", "D1", "D2"};
  in.stations = {"S0", "S1", "S2"};
  return in;
}

/// A dead-end spur J - S (room for two) between docks: whoever is at S must leave through the spur.
inline Instance deadEnd(std::size_t vehicles)
{
  Instance in;
  in.name = "dead_end" + std::to_string(vehicles);
  auto& b = in.builder;
  b.node("J", 0, 0);
  b.node("S", 0, 3, NodeKind::Loading);
  b.node("D0", -3, 0, NodeKind::Dock);
  b.node("D1", 3, 0, NodeKind::Dock);
  b.node("D2", 0, -3, NodeKind::Dock);
  b.arc("J", "S", 2);
  b.arc("J", "D0");
  b.arc("J", "D1");
  b.arc("J", "D2");
  in.docks = {"D0", "D1", "D2"};
  in.docks.resize(vehicles);
  in.stations = {"S"};
  return in;
}

/// Two single-lane corridors N-S and E-W crossing at X; a dock beyond each arm end; tours go to another arm end.
inline Instance crossing(std::size_t vehicles)
{
  Instance in;
  in.name = "crossing" + std::to_string(vehicles);
  in.builder = crossingLayout();
  const std::vector<std::string> docks = {"DN", "DE", "DS", "DW"};
  in.docks.assign(docks.begin(), docks.begin() + static_cast<std::ptrdiff_t>(vehicles));
  in.stations = {"N", "E", "S", "W"};
  in.max_route_sets = vehicles >= 4 ? 4 : vehicles == 3 ? 12 : 16;
  return in;
}

/// The layout where the modified test grants what the Banker's denies (see SafetyTestTest): v loops
/// U X Z Y U from its dock, w goes from its dock at X to a station S off Y and back along the diagonal Y-X.
inline Instance square()
{
  Instance in;
  in.name = "square";
  in.builder = squareLayout();
  in.docks = {"DV", "DW"};
  in.fixed_tours = {
    {{"DV", "U", "X", "Z", "Y", "U", "DV"}, {"DV", "U", "Y", "Z", "X", "U", "DV"}},
    {{"DW", "X", "Y", "S", "Y", "X", "DW"}, {"DW", "X", "Z", "Y", "S", "Y", "X", "DW"}},
  };
  return in;
}

/// A row of docks on 0.8 m spurs (each dock with its spur one resource, entered straight from its junction), a
/// station and a truck at the lane's two ends; junctions pitch apart (2 m: one resource, 2.2 m: each its own).
inline Instance dockRow(std::size_t vehicles, double pitch)
{
  Instance in;
  in.name = "dock_row" + std::to_string(vehicles) + (pitch < 2.1 ? "_tight" : "");
  in.builder = dockRowLayout(static_cast<int>(vehicles), pitch, 0.8);
  in.physical = true;
  for (std::size_t k = 1; k <= vehicles; ++k)
    in.docks.push_back("D" + std::to_string(k));
  in.stations = {"S", "T"};
  in.two_station_tours = vehicles <= 2;
  in.max_route_sets = vehicles >= 3 ? 8 : 16;
  return in;
}

}  // namespace testing
}  // namespace task_scheduler
