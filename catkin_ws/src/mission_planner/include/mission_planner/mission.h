#pragma once
/// Missions (paper Section V): one per pallet ordered, grouped per truck into loading groups.
#include <map>
#include <string>
#include <vector>

#include "mission_planner/truck_order.h"

namespace map_processing
{
class LaneGraph;
}

namespace mission_planner
{
using MissionId = int;

/// m = (input, output): carry one pallet of pallet_type from a loading station to truck.
struct Mission
{
  MissionId id = 0;  ///< index in MissionPlan::missions
  std::string pallet_type;
  std::string truck;
  int stop = 0;   ///< the truck stop the pallet is for
  int group = 0;  ///< loading group at the truck: 0 is loaded first (the last stop, LIFO)
};

/// Pallets a truck loads together, in any order among themselves.
struct LoadingGroup
{
  int stop = 0;
  std::vector<MissionId> missions;
};

struct MissionPlan
{
  std::vector<Mission> missions;
  /// Per truck, its loading groups in loading order: stop n first, stop 1 last.
  std::map<std::string, std::vector<LoadingGroup>> groups;
};

/// One mission per pallet, ids in file order of trucks, stops (n..1) and pallets.
MissionPlan makeMissions(const std::vector<TruckOrder>& orders);
/// Adds one more truck order's missions, numbered on from the plan's last, its loading groups after those its truck
/// has (a truck loads the orders it is given one after another). Everyone who follows the plan (planner, status,
/// simulators' monitors) numbers an order submitted at run time the same way. @return the new missions' ids.
std::vector<MissionId> appendMissions(MissionPlan& plan, const TruckOrder& order);

/// "Truck-2: [A] [A C C] [A B]": the truck's groups in loading order.
std::string loadingGroupsLine(const MissionPlan& plan, const std::string& truck);

/// Checks the orders against the map: every truck is an Unloading station, every pallet type has
/// a Loading station. @throws OrderError naming the file and line.
void validateAgainstMap(const std::vector<TruckOrder>& orders, const map_processing::LaneGraph& graph);

}  // namespace mission_planner
