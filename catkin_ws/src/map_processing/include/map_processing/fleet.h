#pragma once
/// The fleet's conventions every module shares: the paper's vehicle (Table I), the default of every
/// footprint parameter, and how vehicles are named (vehicle i is the one that starts at the i-th dock).
#include <cstddef>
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

}  // namespace map_processing
