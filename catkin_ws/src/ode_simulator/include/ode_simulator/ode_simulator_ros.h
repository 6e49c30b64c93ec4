#pragma once
/// The ode_simulator node: steps the World at a fixed step, publishes /clock, and offers every
/// vehicle the driver topics of docs/vehicle_topics.md. Messages in, messages out; the physics is
/// in World.
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <warehouse_msgs/LiftCommand.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ode_simulator/node_params.h"
#include "ode_simulator/world.h"

namespace ode_simulator
{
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
