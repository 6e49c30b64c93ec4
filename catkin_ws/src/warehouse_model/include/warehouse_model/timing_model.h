#pragma once
/// How long the work takes: what the lower bounds and the figures of a run assume of the vehicles and
/// the stations (warehousim's SimParams and warehouse_status's parameters give it).
#include <string>

namespace warehouse_model
{
struct TimingModel
{
  double speed = 0.5;               ///< m/s, nominal vehicle speed
  double yaw_rate = 1.0;            ///< rad/s, turning in place
  double lift_up_s = 2.0;           ///< s to lift a pallet
  double lift_down_s = 2.0;         ///< s to lower a pallet
  double production_delay_s = 5.0;  ///< a station's next pallet appears this long after the last is taken

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace warehouse_model
