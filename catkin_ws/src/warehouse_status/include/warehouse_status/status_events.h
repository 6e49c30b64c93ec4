#pragma once
/// The other modules' events as warehouse_status receives them, free of ROS (the node translates).
#include <mission_planner/mission.h>

#include <cstdint>
#include <string>
#include <vector>

namespace warehouse_status
{
/// VehicleState's codes.
enum class VehicleMode : std::uint8_t
{
  Idle = 0,
  Moving = 1,
  Waiting = 2,
  Lifting = 3,
  Fault = 4,
  Offline = 5
};

/// One vehicle as the scheduler reports it.
struct VehicleReport
{
  std::string vehicle;
  VehicleMode mode = VehicleMode::Idle;
  double x = 0.0, y = 0.0, theta = 0.0;
  std::uint32_t last_node = 0xffffffffu;  ///< map_processing::kNoNode when unknown
  long mission_id = -1;
  bool loaded = false;
  std::vector<std::uint32_t> route_arcs;
  std::vector<std::uint32_t> granted_arcs;
  double distance_m = 0.0;  ///< 0 when the reporter does not measure it
  double moving_s = 0.0, waiting_s = 0.0, idle_s = 0.0;
};

/// PalletEvent's kinds.
enum class PalletKind : std::uint8_t
{
  Produced = 0,
  Picked = 1,
  Delivered = 2,
  Undeliverable = 3,
  Returned = 4,
  Stranded = 5  ///< on a vehicle that broke down: the mission is pending again, to be picked anew
};

/// A pallet's step. The mission names the pallet (one pallet per mission); the other fields are
/// filled from the mission when the reporter leaves them empty.
struct PalletReport
{
  PalletKind kind = PalletKind::Produced;
  long mission_id = -1;
  std::string pallet_type;
  std::string station;
  std::string vehicle;
  std::string truck;
  std::string reason;
};

/// The planner's counts, with the missions not yet assigned.
struct MissionProgress
{
  std::uint32_t pending = 0, assignable = 0, active = 0, done = 0, undeliverable = 0;
  std::vector<mission_planner::Mission> missions_pending;
};

struct AssignmentReport
{
  std::string vehicle;
  mission_planner::Mission mission;
};

struct CollisionReport
{
  std::string a, b;  ///< b may be "wall"
  double x = 0.0, y = 0.0;
};

}  // namespace warehouse_status
