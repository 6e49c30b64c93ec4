#pragma once
/// What warehouse_status tells its users: the headless progress line and the final report.
#include <string>

#include "warehouse_status/warehouse_state.h"

namespace warehouse_status
{
/// "progress: 5/12 pallets delivered, sim 123.4 s, real-time factor 12.3" (factor: simulated
/// seconds per wall second over the last period; "-" when no wall time has passed).
std::string progressLine(const WarehouseState& state, double sim_advanced_s, double wall_elapsed_s);

/// The report as YAML: map, metrics (Table III), per truck its loading sequence and pallets in
/// order, per vehicle its figures.
std::string reportYaml(const WarehouseState& state);
/// The same metrics as a short Markdown table, with the loading sequences.
std::string reportMarkdown(const WarehouseState& state);

/// Writes <dir>/<stem>.yaml and <dir>/<stem>.md (creating dir). Empty string on success, else
/// the error naming the file.
std::string writeReport(const WarehouseState& state, const std::string& dir, const std::string& stem);

}  // namespace warehouse_status
