#pragma once
/// Parameters of warehouse_status, with their defaults (config/default.yaml mirrors them).
#include <warehouse_params/fields.h>

#include <string>

namespace warehouse_status
{
struct StatusParams
{
  double progress_period_s = 10.0;  ///< s of wall time between headless progress lines
  std::string report_dir = "";      ///< where the final YAML and Markdown report go; empty: none
  double publish_period_s = 0.5;    ///< s of wall time between status, metrics and marker messages
  /// s a station takes to put out its next pallet, for the lower bounds lb_s and lb_tight_s (the vehicles' motion
  /// they assume comes with the lane graph).
  double production_delay_s = 5.0;
  double deadlock_timeout_s = 120.0;  ///< simulated s with missions left and no progress reported

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every field once, by its parameter name (config/default.yaml's).
template <typename P, typename Visit, warehouse_params::IsParams<P, StatusParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("progress_period_s", p.progress_period_s);
  visit("report_dir", p.report_dir);
  visit("publish_period_s", p.publish_period_s);
  visit("production_delay_s", p.production_delay_s);
  visit("deadlock_timeout_s", p.deadlock_timeout_s);
}

}  // namespace warehouse_status
