#pragma once
/// Parameters of warehouse_status, with their defaults (config/default.yaml mirrors them).
#include <warehousim/sim_params.h>

#include <string>

namespace warehouse_status
{
struct StatusParams
{
  double progress_period_s = 10.0;  ///< s of wall time between headless progress lines
  std::string report_dir = "";      ///< where the final YAML and Markdown report go; empty: none
  double publish_period_s = 0.5;    ///< s of wall time between status, metrics and marker messages
  /// The vehicles' nominal figures (speed, lift times, production delay) for the lower bound lb_s;
  /// warehousim's defaults, which are also the simulator's.
  warehousim::SimParams sim;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace warehouse_status
