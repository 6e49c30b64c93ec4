#pragma once
/// Vehicles that do not drive as planned, for the fault scenarios: one that is slower than the others (a worn
/// drive, a heavier load), one that stops for a while (an operator's emergency stop, a blocked sensor) and then
/// goes on, one that breaks down for good (it stops where it is and reports a FAULT), one whose bridge restarts (it
/// forgets its commands and comes back with a new session), and one whose link is cut for a while (it finishes the
/// commands it has; its reports and the commands for it wait for the link, as a resumed GoTo session delivers them). A
/// supervisor must deliver every pallet with them, without a collision or a deadlock: it may wait for them, never on a
/// schedule that assumes they keep it.
#include <cstddef>
#include <string>
#include <vector>

namespace warehousim
{
struct VehicleFault
{
  std::size_t vehicle = 0;    ///< index, agv_1 is 0
  double speed_factor = 1.0;  ///< its speed and turning rate are the nominal ones times this, in (0, 1]
  double pause_at = 0.0;      ///< s of virtual time when it stops (pause_s > 0)
  double pause_s = 0.0;       ///< s it stays stopped, driving and lifting; 0: never
  double offline_at = 0.0;    ///< s of virtual time when its link goes down (offline_s > 0)
  double offline_s = 0.0;     ///< s the link stays down; 0: never (batch runs only: the ROS fleet refuses it)
  double break_at = -1.0;     ///< s of virtual time when it breaks down for good (stops, reports FAULT); < 0: never
  /// s of virtual time when its bridge (or controller) process dies: it stops where it is and forgets the commands
  /// it had not finished; restart_s later the process is back with a new GoTo session (the scheduler sends what is
  /// under way again). restart_s 0: never
  double restart_at = 0.0;
  double restart_s = 0.0;
};

/// Parses SimParams::faults: entries separated by commas, each `agv_N:slow=FACTOR`, `agv_N:pause=START+DURATION`
/// `agv_N:offline=START+DURATION`, `agv_N:restart=START+DURATION` or `agv_N:break=START` (seconds of virtual time),
/// e.g.
/// "agv_2:slow=0.5,agv_3:pause=150+100".
/// @throws std::invalid_argument naming the entry and what is wrong (unknown vehicle among `vehicles`, a factor
///         outside (0, 1], a negative or non-finite time, an unknown kind).
std::vector<VehicleFault> parseFaults(const std::string& spec, std::size_t vehicles);

}  // namespace warehousim
