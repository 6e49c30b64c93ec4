#pragma once
/// The ode_simulator node: runs the Simulation at a fixed step and offers every vehicle the driver topics of
/// docs/vehicle_topics.md. Messages in become calls on Simulation, its Outputs become messages; the node keeps
/// the wall-clock pacing (the sleeps) and what needs ROS (who listens, who publishes).
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <warehouse_msgs/LiftCommand.h>

#include <memory>
#include <string>
#include <vector>

#include "ode_simulator/node_params.h"
#include "ode_simulator/simulation.h"

namespace ode_simulator
{
/// Reads the private parameters (every WorldParams field by its name, map, vehicles, max_time_s), strictly
/// (warehouse_params: a wrong type or a key no field reads is an error).
/// @throws std::invalid_argument naming the parameter at fault.
NodeParams loadNodeParams(const ros::NodeHandle& private_nh);

class OdeSimulatorRos
{
public:
  /// Builds the simulation from the map and advertises every topic.
  /// @throws std::invalid_argument (parameters), std::runtime_error (map) with a message naming the cause.
  OdeSimulatorRos(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const NodeParams& params);
  ~OdeSimulatorRos();

  /// Steps until shutdown (or max_time_s), paced by real_time_factor, servicing callbacks between steps.
  void run();

private:
  struct Vehicle
  {
    std::string name;
    ros::Subscriber cmd_vel, lift_cmd, heartbeat;
    ros::Publisher odom, pose_fix, scan, ground_truth, lift_state;
  };

  void onCmdVel(std::size_t v, const geometry_msgs::Twist& msg);
  void onLiftCmd(std::size_t v, const warehouse_msgs::LiftCommand& msg);
  /// Everything due at one instant, in Outputs' order: the clock after the odometry of the instant, so a
  /// controller whose clock reads t has had t's odometry sent.
  void publish(const Outputs& out);
  void publishLiftState(const LiftReport& report, double time);
  void publishVehicles(const Outputs& out);
  void publishMarkers();
  /// The closest two vehicles have come so far (World::closestApproach), on the log.
  void logClosestApproach();

  Simulation simulation_;
  std::vector<Vehicle> vehicles_;
  ros::Publisher clock_, collisions_, pallet_events_, markers_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace ode_simulator
