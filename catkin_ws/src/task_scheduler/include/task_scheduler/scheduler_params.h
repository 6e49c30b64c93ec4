#pragma once
/// Parameters of task_scheduler, with their defaults (config/default.yaml mirrors them).
#include <warehouse_params/fields.h>

#include <string>

namespace task_scheduler
{
struct SchedulerParams
{
  std::string supervisor = "tpg";  ///< tpg, or a safety test: banker, modified_banker or lookahead
  double tpg_headway_s = 2.0;      ///< tpg: predicted gap behind the vehicle ahead on an arc, s
  double tpg_slack_s = 3.0;        ///< tpg: how long a new plan may keep a planned visit waiting, s
  int tpg_orders = 6;              ///< tpg: priority orders a joint re-plan tries, >= 1
  /// tpg: most vehicle plans a joint re-plan makes over all its orders (0: no bound): one of more than
  /// tpg_plans_max / tpg_orders vehicles tries fewer orders, at least one. Its cost grows with the vehicles times the
  /// orders; a large fleet's shuffled orders rarely beat the first (maps/xl, 500 vehicles: a simulated hour in 54 s of
  /// wall time instead of 86, 206.4 pallets/h instead of 195.6).
  int tpg_plans_max = 72;
  /// tpg: where a joint re-plan takes more than tpg_retry_above vehicles, a vehicle whose route could not be planned
  /// (its work cannot be fitted yet) tries again this much later, or at the next pick, delivery, mission or vehicle
  /// coming or going, s (0: at every change). Each try is a joint re-plan: at every step of a large fleet, a few such
  /// vehicles cost more than everything else.
  double tpg_retry_s = 1.0;
  /// tpg: see tpg_retry_s (0: always). A small fleet tries at every change: waiting there cost the generated halls.
  int tpg_retry_above = 12;
  /// tpg: a vehicle stays where its last work was (a station or truck at a dead end, free of other plans) instead of
  /// driving back to its dock, and is moved on when another plan needs the place.
  bool tpg_rest_at_work = true;
  int k_routes = 5;                   ///< alternative routes tried (k shortest), >= 1
  std::string address = "127.0.0.1";  ///< GoTo server address (loopback by default)
  int port = 7373;                    ///< GoTo server TCP port, 1..65535; 0: a free one (~bound_port)
  double heartbeat_timeout_s = 3.0;   ///< a vehicle silent this long is treated as stopped
  int max_line_bytes = 4096;          ///< longest GoTo message accepted
  int max_connections = 1024;         ///< GoTo connections at once (a fleet of hundreds); more are refused
  /// A vehicle offline this long is taken as broken down for good (TaskScheduler::retire); 0: never.
  double breakdown_timeout_s = 120.0;
  /// With vehicles broken down, one that has work but has reported nothing for this long is taken as trapped by
  /// them (no way round where lanes are one-way or single) and retired too, so that the run ends; 0: never.
  double trapped_timeout_s = 90.0;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every field once, by its parameter name (config/default.yaml's). How the vehicles move is not among them: tpg
/// plans with the motion the lane graph carries (LaneGraph::motion, map_processing's parameters).
template <typename P, typename Visit, warehouse_params::IsParams<P, SchedulerParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("supervisor", p.supervisor);
  visit("tpg_headway_s", p.tpg_headway_s);
  visit("tpg_slack_s", p.tpg_slack_s);
  visit("tpg_orders", p.tpg_orders);
  visit("tpg_plans_max", p.tpg_plans_max);
  visit("tpg_retry_s", p.tpg_retry_s);
  visit("tpg_retry_above", p.tpg_retry_above);
  visit("tpg_rest_at_work", p.tpg_rest_at_work);
  visit("k_routes", p.k_routes);
  visit("address", p.address);
  visit("port", p.port);
  visit("heartbeat_timeout_s", p.heartbeat_timeout_s);
  visit("max_line_bytes", p.max_line_bytes);
  visit("max_connections", p.max_connections);
  visit("breakdown_timeout_s", p.breakdown_timeout_s);
  visit("trapped_timeout_s", p.trapped_timeout_s);
}

}  // namespace task_scheduler
