#pragma once
/// The fleet's conventions every module shares: the paper's vehicle (Table I), the default of every
/// footprint parameter, and how vehicles are named (vehicle i is the one that starts at the i-th dock).
#include <cstddef>
#include <optional>
#include <string>

namespace map_processing
{
constexpr double kTableIVehicleLength = 0.762;  ///< m, the paper's Table I
constexpr double kTableIVehicleWidth = 0.635;   ///< m, the paper's Table I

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
