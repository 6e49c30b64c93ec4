#pragma once
/// The fleet's half of the lock-step with the control side (fleet_ros.h): whether the scheduler's
/// latest vehicle states account for everything the fleet did, so virtual time may go on. ROS-free
/// views of the states and the links, so the rule is tested without a master.
#include <cstdint>
#include <string>
#include <vector>

namespace warehousim
{
/// One vehicle in the scheduler's states (warehouse_msgs/VehicleState).
struct StateView
{
  std::string vehicle;
  std::uint64_t reports = 0;   ///< reports the scheduler has taken in
  std::uint64_t commands = 0;  ///< commands the scheduler has numbered for it in its session
  bool online = false;         ///< not OFFLINE: its session is up as far as the scheduler knows
  bool fault = false;          ///< FAULT: the scheduler has retired it
};

/// The scheduler's states (warehouse_msgs/VehicleStateArray).
struct StatesView
{
  std::uint64_t revision = 0;  ///< 0: the scheduler has not numbered a state yet
  std::uint64_t answered = 0;  ///< the revision the planner has answered (both halves)
  /// the revision the planner's latest mission_status answers: the missions it found undeliverable are known
  std::uint64_t status_answers = 0;
  std::vector<StateView> vehicles;
};

/// One of the fleet's GoTo links.
struct LinkView
{
  std::string vehicle;
  std::uint64_t reports = 0;   ///< reports sent and not refused by the scheduler
  std::uint64_t commands = 0;  ///< commands received in its session
  bool connected = false;      ///< its session is established
  bool broken = false;         ///< it has reported a FAULT (broken down for good)
  bool down = false;           ///< its bridge is down (restart=): no session at all
};

/// Whether states and links account for each other: every vehicle there, every report counted,
/// every command the states follow received (the states and the commands come by two transports,
/// ROS and TCP, whose order nothing guarantees), every connected vehicle online (states from before
/// a connection was taken in predate the planner's view of the whole fleet: going on then starts
/// the run without it), every link that is down shown offline, every broken-down vehicle retired, and the planner
/// has answered the states' revision
/// (with its mission status too).
bool statesCaughtUp(const StatesView& states, const std::vector<LinkView>& links);

}  // namespace warehousim
