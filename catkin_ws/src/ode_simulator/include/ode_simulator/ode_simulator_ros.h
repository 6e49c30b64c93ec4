#pragma once
/// The ode_simulator node: steps the World at a fixed step, publishes /clock, and offers every
/// vehicle the driver topics of docs/vehicle_topics.md. Messages in, messages out; the physics is
/// in World.
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <warehouse_msgs/LiftCommand.h>
#include <warehouse_params/fields.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ode_simulator/world.h"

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
  visit("clock_rate_hz", p.clock_rate_hz);
  visit("control_wait_timeout_s", p.control_wait_timeout_s);
  visitFields(p.world, visit);
}

/// Reads the private parameters (every WorldParams field by its name, map, vehicles, max_time_s), strictly
/// (warehouse_params: a wrong type or a key no field reads is an error).
/// @throws std::invalid_argument naming the parameter at fault.
NodeParams loadNodeParams(const ros::NodeHandle& private_nh);

class OdeSimulatorRos
{
public:
  /// Builds the world from the map and advertises every topic.
  /// @throws std::invalid_argument (parameters), std::runtime_error (map) with a message naming the cause.
  OdeSimulatorRos(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const NodeParams& params);
  ~OdeSimulatorRos();

  /// Steps until shutdown (or max_time_s), paced by real_time_factor, servicing callbacks between steps.
  void run();
  /// Whether a controller driving its vehicle lags behind simulated time (see max_control_lag_s).
  bool controllerLags() const;

private:
  /// The closest two vehicles have come so far (World::closestApproach), on the log.
  void logClosestApproach();
  struct Vehicle
  {
    std::string name;
    ros::Subscriber cmd_vel, lift_cmd;
    ros::Publisher odom, pose_fix, scan, ground_truth, lift_state;
    double last_cmd = -1.0;   ///< simulated time of the last cmd_vel; < 0: none, or timed out
    double heartbeat = -1.0;  ///< stamp of the controller's last heartbeat; < 0: none yet
    ros::Subscriber heartbeat_sub;
    std::uint32_t received = 0;
    std::uint32_t answered = 0;
    std::map<std::uint32_t, LiftResult> results;  ///< answers not published yet (kept in command order)
    LiftState published;
    bool last_ok = true;
    std::string last_reason;
  };

  void onCmdVel(std::size_t v, const geometry_msgs::Twist& msg);
  void onLiftCmd(std::size_t v, const warehouse_msgs::LiftCommand& msg);
  void publishLiftState(std::size_t v);
  void afterStep();
  void publishVehicles(bool odom, bool fix, bool scan);
  void publishMarkers();

  NodeParams params_;
  std::unique_ptr<World> world_;
  std::vector<Vehicle> vehicles_;
  ros::Publisher clock_, collisions_, pallet_events_, markers_;
  tf2_ros::TransformBroadcaster tf_;
  std::mt19937 rng_;
  double next_odom_ = 0.0, next_fix_ = 0.0, next_scan_ = 0.0, next_markers_ = 0.0, next_clock_ = 0.0;
};

}  // namespace ode_simulator
