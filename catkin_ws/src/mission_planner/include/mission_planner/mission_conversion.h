#pragma once
/// Missions to and from their message (warehouse_msgs/Mission): the one conversion the planner's node
/// and warehouse_status use. A mission's input station is "Loading-<type>" until the planner chooses
/// one (it sets input_station to the station it assigned).
#include <warehouse_msgs/Mission.h>

#include "mission_planner/mission.h"

namespace mission_planner
{
warehouse_msgs::Mission toMessage(const Mission& mission);
/// The message's input_station is not kept: a Mission names its pallet type, not a station.
Mission fromMessage(const warehouse_msgs::Mission& message);

}  // namespace mission_planner
