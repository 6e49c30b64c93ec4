#include "warehouse_web/message_json.h"

#include <algorithm>
#include <limits>
#include <set>

namespace warehouse_web
{
namespace
{
const char* kindName(std::uint8_t kind)
{
  switch (kind)
  {
    case warehouse_msgs::GraphNode::LOADING:
      return "loading";
    case warehouse_msgs::GraphNode::UNLOADING:
      return "unloading";
    case warehouse_msgs::GraphNode::DOCK:
      return "dock";
    default:
      return "intersection";
  }
}

const char* visitStateName(std::uint8_t state)
{
  switch (state)
  {
    case warehouse_msgs::TruckVisit::LOADING:
      return "loading";
    case warehouse_msgs::TruckVisit::LEFT:
      return "left";
    default:
      return "waiting";
  }
}

/// The pallets each truck takes next: the group of its earliest mission not yet done, from that group's missions.
/// One pass over the missions for all trucks (their number grows all day in a lifelong run).
std::map<std::string, nlohmann::json> nextPallets(const std::set<std::int64_t>& finished,
                                                  const std::map<std::uint32_t, warehouse_msgs::Mission>& missions)
{
  std::map<std::string, nlohmann::json> next;
  std::map<std::string, std::uint32_t> group;  // of each truck's earliest mission not done
  for (const auto& [id, mission] : missions)
  {
    if (finished.count(id) > 0)
      continue;
    const auto first = group.emplace(mission.output_station, mission.group).first;
    nlohmann::json& pallets = next.emplace(mission.output_station, nlohmann::json::array()).first->second;
    if (mission.group == first->second && pallets.size() < 24)
      pallets.push_back({{"type", mission.pallet_type}, {"stop", mission.stop}, {"mission", id}});
  }
  return next;
}

}  // namespace

std::string stateName(std::uint8_t state)
{
  switch (state)
  {
    case warehouse_msgs::VehicleState::IDLE:
      return "idle";
    case warehouse_msgs::VehicleState::MOVING:
      return "moving";
    case warehouse_msgs::VehicleState::WAITING:
      return "waiting";
    case warehouse_msgs::VehicleState::LIFTING:
      return "lifting";
    case warehouse_msgs::VehicleState::FAULT:
      return "fault";
    case warehouse_msgs::VehicleState::OFFLINE:
      return "offline";
    default:
      return "unknown";
  }
}

nlohmann::json graphJson(const warehouse_msgs::WarehouseGraph& graph)
{
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  const auto extend = [&](double x, double y)
  {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  };
  nlohmann::json nodes = nlohmann::json::array(), arcs = nlohmann::json::array();
  for (const warehouse_msgs::GraphNode& node : graph.nodes)
  {
    extend(node.x, node.y);
    nodes.push_back({{"id", node.id},
                     {"x", node.x},
                     {"y", node.y},
                     {"kind", kindName(node.kind)},
                     {"name", node.name},
                     {"pallet_type", node.pallet_type}});
  }
  for (const warehouse_msgs::GraphArc& arc : graph.arcs)
  {
    nlohmann::json points = nlohmann::json::array();
    for (const geometry_msgs::Point& point : arc.points)
    {
      extend(point.x, point.y);
      points.push_back({point.x, point.y});
    }
    arcs.push_back({{"id", arc.id},
                    {"from", arc.from},
                    {"to", arc.to},
                    {"oneway", arc.oneway != 0},
                    {"capacity", arc.capacity},
                    {"length", arc.length},
                    {"points", std::move(points)}});
  }
  if (graph.nodes.empty())
    min_x = min_y = max_x = max_y = 0.0;
  // map_processing names the map by its file: the page shows the hall's name, not where it lies.
  std::string name = graph.map_name.substr(graph.map_name.find_last_of('/') + 1);
  name = name.substr(0, name.rfind(".mif"));
  return {{"map_name", name},
          {"bounds", {{"min_x", min_x - 1.0}, {"min_y", min_y - 1.0}, {"max_x", max_x + 1.0}, {"max_y", max_y + 1.0}}},
          {"nodes", std::move(nodes)},
          {"arcs", std::move(arcs)},
          {"vehicle",
           {{"length", graph.vehicle_length},
            {"width", graph.vehicle_width},
            {"load_length", graph.load_length},
            {"load_width", graph.load_width}}}};
}

nlohmann::json floorJson(const nav_msgs::OccupancyGrid& grid)
{
  const std::uint32_t width = grid.info.width, height = grid.info.height;
  nlohmann::json runs = nlohmann::json::array();
  if (grid.data.size() == static_cast<std::size_t>(width) * height)
    for (std::uint32_t row = 0; row < height; ++row)
      for (std::uint32_t col = 0; col < width;)
      {
        if (grid.data[row * width + col] != 100)
        {
          ++col;
          continue;
        }
        const std::uint32_t first = col;
        while (col < width && grid.data[row * width + col] == 100)
          ++col;
        runs.push_back({row, first, col - 1});
      }
  return {{"resolution", grid.info.resolution},
          {"origin_x", grid.info.origin.position.x},
          {"origin_y", grid.info.origin.position.y},
          {"width", width},
          {"height", height},
          {"runs", std::move(runs)}};
}

nlohmann::json vehiclesJson(const warehouse_msgs::VehicleStateArray& states)
{
  nlohmann::json vehicles = nlohmann::json::array();
  for (const warehouse_msgs::VehicleState& state : states.vehicles)
    vehicles.push_back({{"name", state.vehicle},
                        {"state", stateName(state.state)},
                        {"x", state.pose.x},
                        {"y", state.pose.y},
                        {"theta", state.pose.theta},
                        {"loaded", state.loaded != 0},
                        {"pallet_type", state.pallet_type},
                        {"mission", state.mission_id},
                        {"route", state.route_arcs},
                        {"granted", state.granted_arcs},
                        {"distance_m", state.distance_m},
                        {"fault", state.fault}});
  return vehicles;
}

nlohmann::json statusJson(const warehouse_msgs::WarehouseStatus& status,
                          const std::map<std::uint32_t, warehouse_msgs::Mission>& missions)
{
  nlohmann::json stations = nlohmann::json::array(), trucks = nlohmann::json::array();
  for (const warehouse_msgs::StationStatus& station : status.stations)
    stations.push_back({{"name", station.name},
                        {"pallet_type", station.pallet_type},
                        {"node", station.node},
                        {"stock", station.stock},
                        {"picked", station.picked},
                        {"pending", station.pending}});
  std::set<std::int64_t> finished(status.done_ids.begin(), status.done_ids.end());
  finished.insert(status.undeliverable_ids.begin(), status.undeliverable_ids.end());
  std::map<std::string, nlohmann::json> next = nextPallets(finished, missions);
  for (const warehouse_msgs::TruckStatus& truck : status.trucks)
  {
    nlohmann::json pallets = nlohmann::json::array(), visits = nlohmann::json::array();
    for (std::size_t k = 0; k < truck.pallet_types.size() && k < truck.stops.size(); ++k)
      pallets.push_back({{"type", truck.pallet_types[k]}, {"stop", truck.stops[k]}});
    for (const warehouse_msgs::TruckVisit& visit : truck.visits)
      visits.push_back({{"source", visit.source},
                        {"state", visitStateName(visit.state)},
                        {"pallets", visit.pallets},
                        {"loaded", visit.loaded},
                        {"undeliverable", visit.undeliverable}});
    trucks.push_back({{"name", truck.name},
                      {"node", truck.node},
                      {"ordered", truck.ordered},
                      {"loaded", truck.loaded},
                      {"loading", truck.loading},
                      {"order_violations", truck.order_violations},
                      {"pallets", std::move(pallets)},
                      {"next", next.count(truck.name) > 0 ? std::move(next[truck.name]) : nlohmann::json::array()},
                      {"visits", std::move(visits)}});
  }
  const warehouse_msgs::Metrics& m = status.metrics;
  return {{"stations", std::move(stations)},
          {"trucks", std::move(trucks)},
          {"missions",
           {{"pending", status.missions_pending},
            {"active", status.missions_active},
            {"done", status.missions_done},
            {"undeliverable", status.missions_undeliverable}}},
          {"metrics",
           {{"distance_m", m.distance_m},
            {"time_s", m.time_s},
            {"pallets", m.pallets},
            {"pallets_ordered", m.pallets_ordered},
            {"pallets_undeliverable", m.pallets_undeliverable},
            {"idle_pct", m.idle_pct},
            {"waiting_pct", m.waiting_pct},
            {"deadlocks", m.deadlocks},
            {"collisions", m.collisions},
            {"order_violations", m.order_violations},
            {"lb_s", m.lb_s},
            {"lb_tight_s", m.lb_tight_s},
            {"complete", m.complete != 0},
            {"loading", m.loading}}}};
}

}  // namespace warehouse_web
