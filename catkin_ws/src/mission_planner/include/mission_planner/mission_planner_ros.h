#pragma once
/// The mission_planner node: orders in, assignments out. Callbacks translate and call MissionPlanner.
#include <map_processing/lane_graph.h>
#include <ros/ros.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <memory>
#include <optional>
#include <set>
#include <string>

#include "mission_planner/mission_planner.h"

namespace mission_planner
{
/// Every parameter of the node, loaded in one place.
struct PlannerNodeParams
{
  std::string scenario_dir;  ///< required: one truck order XML file per truck
  PlannerParams planner;
  /// At start, how long (ROS time from the first vehicle states) to wait for the whole fleet to be
  /// online before dispatching to part of it. Under a simulator's paused clock: until all are in.
  double fleet_wait_s = 5.0;
};

/// Reads ~scenario_dir and the PlannerParams fields (same names).
/// @throws std::invalid_argument naming the parameter that is missing or invalid.
PlannerNodeParams loadPlannerNodeParams(const ros::NodeHandle& private_nh);

/// A VehicleState as the planner sees it: idle when it carries no mission and is not faulty or offline.
VehicleStatus fromMessage(const warehouse_msgs::VehicleState& state);

class MissionPlannerRos
{
public:
  /// Reads and checks the orders now (a bad order file is a fatal error naming file and line);
  /// starts planning once the graph arrives.
  MissionPlannerRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

private:
  void onGraph(const warehouse_msgs::WarehouseGraph& message);
  void onVehicles(const warehouse_msgs::VehicleStateArray& message);
  void onPalletEvent(const warehouse_msgs::PalletEvent& event);
  void replan();
  /// The states into the planner: broken-down vehicles (FAULT) leave it, what they block is closed.
  void updateVehicles(const warehouse_msgs::VehicleStateArray& states);
  /// Answers the latest vehicle states' revision once every pallet event before it has arrived.
  void answerPending();
  bool waitingForFleet(const warehouse_msgs::VehicleStateArray& message);
  void publishAssignments(const std::vector<Dispatch>& dispatched, std::uint64_t answers);
  void publishStatus(std::uint64_t answers = 0);

  PlannerNodeParams params_;
  std::vector<TruckOrder> orders_;
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::unique_ptr<MissionPlanner> planner_;
  // Lock-step with the scheduler (warehouse_msgs/VehicleStateArray): revisions answered, events seen.
  std::uint64_t answered_ = 0;
  std::uint64_t events_seen_ = 0;
  std::optional<warehouse_msgs::VehicleStateArray> pending_;
  std::optional<ros::Time> first_states_;
  bool fleet_complete_ = false;
  std::set<MissionId> logged_undeliverable_;  ///< already logged with their reasons
  ros::Subscriber graph_sub_, vehicles_sub_, events_sub_;
  ros::Publisher assignments_pub_, status_pub_;
};

}  // namespace mission_planner
