#pragma once
/// The figures of a lifelong run, where truck orders keep arriving (mission_planner order_stream.h): what the fleet
/// delivers per hour in its steady state, and how long an order waits for its last pallet. The first warmup_s are
/// left out of every rate: the fleet starts empty at its docks, and the first orders find it idle.
#include <mission_planner/mission.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "warehouse_model/delivery.h"

namespace warehouse_model
{
struct OrderRecord
{
  double arrived = 0.0;       ///< s
  std::vector<int> missions;  ///< one per pallet
};

struct LifelongMetrics
{
  double warmup_s = 0.0;
  double window_s = 0.0;          ///< from warmup_s to the end of the run
  double throughput_per_h = 0.0;  ///< pallets delivered within the window, per hour of it
  /// Order latency: from its arrival to its last pallet delivered, over the orders that arrived within the window
  /// and were finished by the end (orders_open says how many were not: many means the fleet cannot keep up, and
  /// the latencies then flatter it). NaN when none was finished.
  double latency_mean_s = 0.0;
  double latency_p95_s = 0.0;    ///< nearest rank; NaN when none was finished
  int orders = 0;                ///< arrived within the window
  int orders_open = 0;           ///< of those, not finished at the end
  double utilisation_pct = 0.0;  ///< of the vehicles' time within the window, the share not idle
};

/// delivered: mission -> when its pallet was delivered. idle_in_window_s: the fleet's idle seconds within the
/// window (summed over vehicles). @throws std::invalid_argument if end_s <= warmup_s or vehicles is 0.
LifelongMetrics lifelongMetrics(const std::vector<OrderRecord>& orders, const std::map<int, double>& delivered,
                                double warmup_s, double end_s, double idle_in_window_s, std::size_t vehicles);

/// A lifelong run's length and warm-up as a node's parameters give them (duration_s 0: not a lifelong run): "" if
/// valid, a warm-up < 0 made a sixth of the run; else "duration_s: ..." or "warmup_s: ...".
std::string settleLifelongWindow(double duration_s, double& warmup_s);

/// When each mission's pallet was loaded, as a truck's crew counts them without asking the control system (a
/// simulator's deliveries name a pallet, not a mission): each delivery fills the first mission of its truck, in
/// loading order, of its type, not yet filled and not given up. A delivery no such mission wants (a violation, which
/// the monitors count) fills none. deliveries in time order.
std::map<int, double> deliveredByLoadingOrder(const std::vector<Delivery>& deliveries,
                                              const mission_planner::MissionPlan& plan,
                                              const std::set<int>& given_up = {});

/// "throughput_per_h=<> latency_mean_s=<> latency_p95_s=<> utilisation_pct=<> orders=<> orders_open=<>
/// warmup_s=<> window_s=<>"
std::string lifelongLine(const LifelongMetrics& metrics);

}  // namespace warehouse_model
