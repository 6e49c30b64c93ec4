#pragma once
/// A pallet handed to a truck: what both simulators record and every figure of a run is computed from.
#include <cstddef>
#include <string>

namespace warehouse_model
{
struct Delivery
{
  std::string truck;
  std::string pallet_type;
  int pallet = -1;
  std::size_t vehicle = 0;  ///< index in the fleet (agv_<vehicle + 1>)
  double time = 0.0;        ///< when the system learns of it
};

}  // namespace warehouse_model
