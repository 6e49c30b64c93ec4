#pragma once
/// The fleet's conventions every module shares: the paper's vehicle (Table I), the default of every
/// footprint parameter, how the vehicles move, and how they are named (vehicle i is the one that starts at the
/// i-th dock).
#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>

namespace map_processing
{
constexpr double kTableIVehicleLength = 0.762;  ///< m, the paper's Table I
constexpr double kTableIVehicleWidth = 0.635;   ///< m, the paper's Table I

/// How the vehicles move, as every plan and figure of the control side assumes it: the scheduler's timed plans,
/// the planner's time costs, warehouse_status's lower bounds. It travels with the lane graph (LaneGraph::motion,
/// the WarehouseGraph message), like the footprint, so that it is set once, in map_processing's parameters. The
/// defaults are warehousim's vehicle (the paper's discrete model at 0.5 m/s).
struct VehicleMotion
{
  double speed = 0.5;            ///< m/s, cruising
  double yaw_rate = 1.0;         ///< rad/s, turning in place
  double turn_threshold = 0.05;  ///< rad of heading change below which a vehicle drives on instead of turning
  double lift_up_s = 2.0;        ///< s to lift a pallet
  double lift_down_s = 2.0;      ///< s to lower one
  /// The longer of the two: what a plan allows for either.
  double liftS() const { return std::max(lift_up_s, lift_down_s); }
  /// Empty if valid, else "parameter: what is wrong", by map_processing's parameter names (vehicle_speed, ...).
  std::string validate() const;
  /// Empty if other is the same motion (to 1e-6), else its fields that differ, "vehicle_speed 0.5 against 0.417, ...".
  std::string differences(const VehicleMotion& other) const;
};

/// "agv_1" for index 0: the name the scheduler, the simulators and the vehicles' namespaces use.
inline std::string vehicleName(std::size_t index)
{
  return "agv_" + std::to_string(index + 1);
}

/// The index vehicleName gives this name, if it is one of a fleet of count ("agv_01", "agv_0", "agv_x" and
/// "agv_" followed by more than count are nobody).
inline std::optional<std::size_t> vehicleIndex(const std::string& name, std::size_t count)
{
  const std::string prefix = "agv_";
  if (name.size() <= prefix.size() || name.size() > prefix.size() + 9 || name.compare(0, prefix.size(), prefix) != 0 ||
      name.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
    return std::nullopt;
  const std::size_t number = std::stoul(name.substr(prefix.size()));
  if (number == 0 || number > count || vehicleName(number - 1) != name)
    return std::nullopt;
  return number - 1;
}

}  // namespace map_processing
