#pragma once
/// Parameters of warehouse_status, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace warehouse_status
{
struct StatusParams
{
  double progress_period_s = 10.0;  ///< s of wall time between headless progress lines
  std::string report_dir = "";      ///< where the final YAML and Markdown report go; empty: none

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace warehouse_status
