#pragma once
/// The figures of one run (the paper's Table III), how they print, and a lower bound on the time.
#include <map_processing/lane_graph.h>
#include <mission_planner/mission.h>

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "warehouse_model/delivery.h"
#include "warehouse_model/timing_model.h"

namespace warehouse_model
{
struct RunMetrics
{
  double distance_m = 0.0;   ///< total driven by all vehicles
  double time_s = 0.0;       ///< start to the last pallet delivered
  int pallets = 0;           ///< delivered
  double idle_pct = 0.0;     ///< mean share of the time a vehicle is idle at its dock
  double waiting_pct = 0.0;  ///< mean share of the time a vehicle is stopped by the supervisor
  int deadlocks = 0;
  int collisions = 0;
  int order_violations = 0;
  int lost_or_duplicated = 0;
  double lb_s = 0.0;        ///< lower bound on time_s (loaded driving, single missions, production)
  double lb_tight_s = 0.0;  ///< a lower bound a schedule can approach (lower_bound.h)
  /// Per truck, the pallet types as Table II writes them ("BA-CCA-A"): see loadingSequences().
  std::map<std::string, std::string> loading;
};

/// Table III's shares for one vehicle: its idle and waiting seconds up to m.time_s, each as a share of
/// m.time_s over a fleet of `fleet` vehicles (summed over the fleet, the means). Nothing while time_s is 0.
void addVehicleShares(RunMetrics& m, double idle_s, double waiting_s, double fleet);

/// "distance_m=<> time_s=<> pallets=<> idle_pct=<> waiting_pct=<> deadlocks=<> collisions=<> order_violations=<>
/// lb_s=<> lb_tight_s=<>"
std::string metricsLine(const RunMetrics& metrics);

/// Table II's notation: each truck's pallet types from its door (stop 1 first, so the reverse of the
/// loading order), a '-' between stops.
std::map<std::string, std::string> loadingSequences(const std::vector<Delivery>& deliveries,
                                                    const mission_planner::MissionPlan& plan);

/// A lower bound on the time of any schedule: the largest of (a) all loaded driving and lifting
/// spread evenly over the vehicles, (b) the longest single mission from the nearest dock, (c) each
/// loading station's pallets produced one after another.
double timeLowerBound(const map_processing::LaneGraph& graph, const mission_planner::MissionPlan& plan,
                      const TimingModel& params, std::size_t vehicles);

}  // namespace warehouse_model
