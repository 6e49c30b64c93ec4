#include "warehouse_status/status_markers.h"

#include <map_processing/graph_conversion.h>

#include <cmath>
#include <cstdio>

namespace warehouse_status
{
namespace
{
using visualization_msgs::Marker;

Marker make(const std::string& ns, int id, int type, const ros::Time& stamp)
{
  Marker m;
  m.header.frame_id = "map";
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  return m;
}

void colour(Marker& m, float r, float g, float b, float a = 1.0f)
{
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
}

Marker text(const std::string& ns, int id, const ros::Time& stamp, double x, double y, const std::string& words)
{
  Marker m = make(ns, id, Marker::TEXT_VIEW_FACING, stamp);
  m.pose.position.x = x;
  m.pose.position.y = y;
  m.pose.position.z = 1.2;
  m.scale.z = 0.5;
  m.text = words;
  colour(m, 1.0f, 1.0f, 1.0f);
  return m;
}

/// The arcs as one line strip (points of each arc in order; arcs may run either way).
Marker arcsStrip(const map_processing::LaneGraph& graph, const std::vector<std::uint32_t>& arcs, const std::string& ns,
                 int id, const ros::Time& stamp)
{
  Marker m = make(ns, id, Marker::LINE_LIST, stamp);
  for (std::uint32_t arc : arcs)
  {
    if (arc >= graph.arcs().size())
      continue;
    const map_processing::Polyline& points = graph.arc(arc).points;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      for (const map_processing::Point2& p : {points[i], points[i + 1]})
      {
        geometry_msgs::Point point;
        point.x = p.x;
        point.y = p.y;
        point.z = 0.05;
        m.points.push_back(point);
      }
  }
  return m;
}

}  // namespace

std::array<float, 3> modeColour(VehicleMode mode)
{
  switch (mode)
  {
    case VehicleMode::Idle:
      return {0.6f, 0.6f, 0.6f};
    case VehicleMode::Moving:
      return {0.1f, 0.8f, 0.2f};
    case VehicleMode::Waiting:
      return {1.0f, 0.6f, 0.0f};
    case VehicleMode::Lifting:
      return {0.2f, 0.4f, 1.0f};
    case VehicleMode::Fault:
      return {0.9f, 0.1f, 0.1f};
    case VehicleMode::Offline:
      return {0.1f, 0.1f, 0.1f};
  }
  return {1.0f, 1.0f, 1.0f};
}

visualization_msgs::MarkerArray statusMarkers(const WarehouseState& state, const ros::Time& stamp)
{
  visualization_msgs::MarkerArray out;
  const map_processing::LaneGraph* graph = state.graph();
  if (graph)
    for (Marker m : map_processing::toMarkers(*graph).markers)
    {
      m.ns = "graph/" + m.ns;
      m.header.stamp = stamp;
      out.markers.push_back(m);
    }
  int id = 0;
  for (const auto& [name, vehicle] : state.vehicles())
  {
    const VehicleReport& r = vehicle.last;
    Marker body = make("vehicles", id, Marker::CUBE, stamp);
    body.pose.position.x = r.x;
    body.pose.position.y = r.y;
    body.pose.position.z = 0.2;
    body.pose.orientation.z = std::sin(r.theta / 2.0);
    body.pose.orientation.w = std::cos(r.theta / 2.0);
    // The vehicle and its load as the lanes were built for them (the graph's footprint; Table I without one).
    const map_processing::VehicleFootprint footprint = graph ? graph->footprint() : map_processing::VehicleFootprint();
    body.scale.x = footprint.vehicle_length;
    body.scale.y = footprint.vehicle_width;
    body.scale.z = 0.4;
    const auto rgb = modeColour(r.mode);
    colour(body, rgb[0], rgb[1], rgb[2]);
    out.markers.push_back(body);
    // Beside the body, not on it: the label would hide the vehicle and its colour at the scale of a hall.
    out.markers.push_back(text("vehicle_labels", id, stamp, r.x, r.y + 0.7, name + " " + modeName(r.mode)));

    Marker pallet = make("pallets", id, Marker::CUBE, stamp);
    pallet.pose = body.pose;
    pallet.pose.position.z = 0.55;
    // The load's outline, or a token 0.5 m pallet on a graph without one.
    pallet.scale.x = footprint.load_length > 0.0 ? footprint.load_length : 0.5;
    pallet.scale.y = footprint.load_width > 0.0 ? footprint.load_width : 0.5;
    pallet.scale.z = 0.3;
    colour(pallet, 0.6f, 0.4f, 0.2f);
    if (!r.loaded && vehicle.pallet < 0)
      pallet.action = Marker::DELETE;
    out.markers.push_back(pallet);

    if (graph)
    {
      Marker route = arcsStrip(*graph, r.route_arcs, "routes", id, stamp);
      route.scale.x = 0.08;
      colour(route, rgb[0], rgb[1], rgb[2], 0.5f);
      Marker granted = arcsStrip(*graph, r.granted_arcs, "granted_arcs", id, stamp);
      granted.scale.x = 0.2;
      colour(granted, rgb[0], rgb[1], rgb[2], 0.9f);
      for (Marker* m : {&route, &granted})
        if (m->points.empty())
          m->action = Marker::DELETE;
      out.markers.push_back(route);
      out.markers.push_back(granted);
    }
    ++id;
  }
  id = 0;
  for (const auto& [name, station] : state.stations())
  {
    if (!graph || station.node >= graph->nodes().size())
      continue;
    const map_processing::Point2 p = graph->node(station.node).position;
    char words[128];
    std::snprintf(words, sizeof words, "%s stock %d, picked %d", name.c_str(), station.stock(), station.picked);
    // Below the station: the lane graph's own label of it is drawn at the node (map_processing markers).
    out.markers.push_back(text("stations", id++, stamp, p.x, p.y - 0.7, words));
  }
  id = 0;
  const std::map<std::string, std::string> sequences = state.loadingSequences();
  std::map<std::string, int> ordered;
  for (const auto& [mission_id, mission] : state.missions())
    ++ordered[mission.truck];
  for (const auto& [name, truck] : state.trucks())
  {
    if (!graph || truck.node >= graph->nodes().size() || graph->node(truck.node).name != name)
      continue;
    const map_processing::Point2 p = graph->node(truck.node).position;
    const int loaded = static_cast<int>(truck.loaded.size());
    const int want = std::max(ordered[name], 1);
    const auto sequence = sequences.find(name);
    char words[192];
    std::snprintf(words, sizeof words, "%s %d/%d %s", name.c_str(), loaded, ordered[name],
                  sequence == sequences.end() ? "" : sequence->second.c_str());
    out.markers.push_back(text("trucks", id, stamp, p.x, p.y + 0.6, words));
    // Loading progress: a bar that fills up, green when complete.
    Marker bar = make("truck_progress", id, Marker::CUBE, stamp);
    const double fraction = std::min(1.0, static_cast<double>(loaded) / want);
    bar.scale.x = std::max(0.01, 2.0 * fraction);
    bar.scale.y = 0.25;
    bar.scale.z = 0.1;
    bar.pose.position.x = p.x - 1.0 + bar.scale.x / 2.0;
    bar.pose.position.y = p.y - 0.6;
    colour(bar, fraction >= 1.0 ? 0.1f : 0.9f, 0.8f, 0.1f);
    out.markers.push_back(bar);
    ++id;
  }
  return out;
}

}  // namespace warehouse_status
