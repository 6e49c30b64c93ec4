#include "mission_planner/mission_conversion.h"

namespace mission_planner
{
warehouse_msgs::Mission toMessage(const Mission& mission)
{
  warehouse_msgs::Mission out;
  out.id = static_cast<std::uint32_t>(mission.id);
  out.pallet_type = mission.pallet_type;
  out.input_station = "Loading-" + mission.pallet_type;
  out.output_station = mission.truck;
  out.stop = static_cast<std::uint32_t>(mission.stop);
  out.group = static_cast<std::uint32_t>(mission.group);
  return out;
}

Mission fromMessage(const warehouse_msgs::Mission& message)
{
  Mission mission;
  mission.id = static_cast<MissionId>(message.id);
  mission.pallet_type = message.pallet_type;
  mission.truck = message.output_station;
  mission.stop = static_cast<int>(message.stop);
  mission.group = static_cast<int>(message.group);
  return mission;
}

}  // namespace mission_planner
