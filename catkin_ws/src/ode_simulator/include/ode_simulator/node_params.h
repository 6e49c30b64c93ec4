#pragma once
/// Parameters of the ode_simulator node: the map and fleet, the pacing against controllers, and the world's
/// (WorldParams). ROS-free: Simulation takes them; the node reads them (loadNodeParams).
#include <warehouse_params/fields.h>

#include <string>

#include "ode_simulator/world_params.h"

namespace ode_simulator
{
struct NodeParams
{
  std::string map;          ///< MIF file of the floorplan (required)
  int vehicles = 0;         ///< 0 = one per dock; more than the docks: the extra ones start on free lane points
  double max_time_s = 0.0;  ///< simulated seconds after which the node exits; 0 = never
  /// Simulated time starts only once every vehicle's cmd_vel has a publisher (its controller is up).
  bool wait_for_controllers = false;
  /// > 0: time waits while a vehicle's controller is this far (simulated s) behind, by the stamp of
  /// its heartbeat topic, so a loaded machine slows the simulation instead of the controllers
  /// going blind. The heartbeat: `<vehicle>/<controller_heartbeat>`, a PoseWithCovarianceStamped
  /// the controller publishes every control period (agv_controller's `pose`).
  double max_control_lag_s = 0.0;
  std::string controller_heartbeat = "pose";
  /// Wall s to wait at start for the lane graph on /warehouse_graph (map_processing's, latched), which gives the
  /// world its stations and start poses; then the node stops, saying so.
  double graph_wait_s = 60.0;
  /// /clock messages per simulated second; 0: every step. Every node of the graph takes each one,
  /// so a fast simulation with many nodes wants fewer.
  double clock_rate_hz = 0.0;
  /// Wall s a lagging controller may hold time, then time goes on (it may have died). Long: a shared machine
  /// can starve a controller for seconds, and going on then blinds all of them at once (odometry timeouts).
  double control_wait_timeout_s = 30.0;
  WorldParams world;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Every parameter of the node once (WorldParams's by theirs).
template <typename P, typename Visit, warehouse_params::IsParams<P, NodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("map", p.map);
  visit("vehicles", p.vehicles);
  visit("max_time_s", p.max_time_s);
  visit("wait_for_controllers", p.wait_for_controllers);
  visit("max_control_lag_s", p.max_control_lag_s);
  visit("controller_heartbeat", p.controller_heartbeat);
  visit("graph_wait_s", p.graph_wait_s);
  visit("clock_rate_hz", p.clock_rate_hz);
  visit("control_wait_timeout_s", p.control_wait_timeout_s);
  visitFields(p.world, visit);
}

}  // namespace ode_simulator
