#pragma once
/// What the scheduler sends to vehicles: GoTo and lift commands. The GoTo TCP server implements it
/// for real sessions; warehousim implements it in-process for batch runs.
#include <cstdint>
#include <string>

#include "map_processing/lane_graph.h"

namespace task_scheduler
{
/// Follow path to its end; commands queue behind each other on the vehicle, which reports the
/// returned reference when it reaches the end of each.
struct GotoCommand
{
  std::string vehicle;
  map_processing::NodeId node = map_processing::kNoNode;  ///< the node the path leads to (or towards)
  map_processing::Polyline path;
  bool stop = false;  ///< stop precisely at the end (a station, the parking)
};

class VehicleLink
{
public:
  virtual ~VehicleLink() = default;
  /// @return the command's reference, echoed in the vehicle's arrival report
  virtual std::uint64_t sendGoto(const GotoCommand& command) = 0;
  /// @return the command's reference, echoed in the vehicle's lift report
  virtual std::uint64_t sendLift(const std::string& vehicle, bool up) = 0;
};

}  // namespace task_scheduler
