#include "mission_planner/mission.h"

#include <map_processing/lane_graph.h>

#include <set>
#include <sstream>

namespace mission_planner
{
MissionPlan makeMissions(const std::vector<TruckOrder>& orders)
{
  MissionPlan plan;
  for (const TruckOrder& order : orders)
    appendMissions(plan, order);
  return plan;
}

std::vector<MissionId> appendMissions(MissionPlan& plan, const TruckOrder& order)
{
  std::vector<MissionId> added;
  std::vector<LoadingGroup>& groups = plan.groups[order.truck];
  for (auto stop = order.stops.rbegin(); stop != order.stops.rend(); ++stop)
  {
    LoadingGroup group;
    group.stop = stop->id;
    for (const PalletRequest& request : stop->pallets)
      for (int k = 0; k < request.quantity; ++k)
      {
        Mission mission;
        mission.id = static_cast<MissionId>(plan.missions.size());
        mission.pallet_type = request.type;
        mission.truck = order.truck;
        mission.stop = stop->id;
        mission.group = static_cast<int>(groups.size());
        group.missions.push_back(mission.id);
        added.push_back(mission.id);
        plan.missions.push_back(mission);
      }
    groups.push_back(group);
  }
  return added;
}

std::string loadingGroupsLine(const MissionPlan& plan, const std::string& truck)
{
  std::ostringstream line;
  line << truck << ":";
  const auto it = plan.groups.find(truck);
  if (it == plan.groups.end())
    return line.str();
  for (const LoadingGroup& group : it->second)
  {
    line << " [";
    for (std::size_t k = 0; k < group.missions.size(); ++k)
      line << (k ? " " : "") << plan.missions[group.missions[k]].pallet_type;
    line << "]";
  }
  return line.str();
}

void validateAgainstMap(const std::vector<TruckOrder>& orders, const map_processing::LaneGraph& graph)
{
  using map_processing::NodeKind;
  std::set<std::string> types;
  for (map_processing::NodeId id : graph.stations(NodeKind::Loading))
    types.insert(graph.node(id).pallet_type);
  for (const TruckOrder& order : orders)
  {
    const map_processing::NodeId truck = graph.findStation(order.truck);
    if (truck == map_processing::kNoNode || graph.node(truck).kind != NodeKind::Unloading)
      throw OrderError(order.file, order.line, order.truck + " is not an Unloading station of the map");
    for (const TruckStop& stop : order.stops)
      for (const PalletRequest& pallet : stop.pallets)
        if (!types.count(pallet.type))
          throw OrderError(
            order.file, pallet.line,
            "pallet type " + pallet.type + " has no Loading station in the map (e.g. Loading-" + pallet.type + ")");
  }
}

}  // namespace mission_planner
