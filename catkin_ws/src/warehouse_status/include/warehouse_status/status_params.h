#pragma once
/// Parameters of warehouse_status, with their defaults (config/default.yaml mirrors them).
#include <warehouse_model/timing_model.h>

#include <string>

namespace warehouse_status
{
struct StatusParams
{
  double progress_period_s = 10.0;  ///< s of wall time between headless progress lines
  std::string report_dir = "";      ///< where the final YAML and Markdown report go; empty: none
  double publish_period_s = 0.5;    ///< s of wall time between status, metrics and marker messages
  /// The vehicles' nominal figures (speed, yaw rate, lift times, production delay) for the lower
  /// bounds lb_s and lb_tight_s; warehouse_model's defaults, which are also the simulators'.
  warehouse_model::TimingModel timing;
  double deadlock_timeout_s = 120.0;  ///< simulated s with missions left and no progress reported

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace warehouse_status
