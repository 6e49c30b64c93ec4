#pragma once
/// How long the work takes: what the lower bounds and the figures of a run assume of the vehicles (how they move,
/// the lane graph's VehicleMotion) and of the stations (production).
#include <map_processing/fleet.h>

#include <string>

namespace warehouse_model
{
struct TimingModel
{
  map_processing::VehicleMotion vehicle;  ///< how the vehicles move: the lane graph's (LaneGraph::motion)
  double production_delay_s = 5.0;        ///< a station's next pallet appears this long after the last is taken

  /// Empty if valid, else "field: what is wrong" (the vehicle's by map_processing's parameter names).
  std::string validate() const;
};

}  // namespace warehouse_model
