#pragma once
/// The mission_planner node: orders in, assignments out. Callbacks translate and call MissionPlanner.
#include <map_processing/lane_graph.h>
#include <ros/ros.h>
#include <warehouse_msgs/AcceptedOrders.h>
#include <warehouse_msgs/AssignmentArray.h>
#include <warehouse_msgs/GetMissionRecord.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/OrderResult.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/SetVehicleService.h>
#include <warehouse_msgs/SubmitOrder.h>
#include <warehouse_msgs/VehicleNames.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mission_planner/accepted_orders.h"
#include "mission_planner/mission_planner.h"

namespace mission_planner
{
/// Every parameter of the node, loaded in one place.
struct PlannerNodeParams
{
  std::string scenario_dir;  ///< required: one truck order XML file per truck
  PlannerParams planner;
  /// At start, how long (from the first vehicle states, in ROS time and in wall time alike) to wait for the whole
  /// fleet to be online before dispatching to part of it. Under a simulator's paused clock: until all are in.
  double fleet_wait_s = 5.0;
  /// Where the orders accepted while running are kept (accepted_orders.h), so that the planner started again mid-run
  /// plans them too; relative: in the ROS log directory (the launch gives each run its own). "": not kept.
  std::string accepted_orders_file;
};

/// Every parameter of the node once (PlannerParams's by theirs).
template <typename P, typename Visit, warehouse_params::IsParams<P, PlannerNodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("scenario_dir", p.scenario_dir);
  visitFields(p.planner, visit);
  visit("fleet_wait_s", p.fleet_wait_s);
  visit("accepted_orders_file", p.accepted_orders_file);
}

/// Reads ~scenario_dir and the PlannerParams fields (same names), strictly (warehouse_params).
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
  /// A numbered pallet event, live or from the scheduler's record: applied only if it is the next in seq order.
  void takeInOrder(const warehouse_msgs::PalletEvent& event);
  /// One pallet event into the planner.
  void apply(const warehouse_msgs::PalletEvent& event);
  /// A planner that starts mid-run, or missed events: takes the events it missed and (at its start) the missions
  /// the vehicles hold from the scheduler's record (service mission_record). @return the record, or nothing if
  /// the scheduler did not answer.
  std::optional<warehouse_msgs::GetMissionRecord::Response> takeRecord();
  /// The missions the vehicles of states hold, if states are as of every event and answer of ours: they must
  /// agree with the plan (see MissionPlanner::reconcile).
  void reconcile(const warehouse_msgs::VehicleStateArray& states);
  void replan();
  /// The states into the planner: broken-down vehicles (FAULT) leave it, what they block is closed.
  void updateVehicles(const warehouse_msgs::VehicleStateArray& states);
  /// Answers the latest vehicle states' revision once every pallet event before it has arrived.
  void answerPending();
  bool waitingForFleet(const warehouse_msgs::VehicleStateArray& message);
  /// @return what was published.
  warehouse_msgs::AssignmentArray publishAssignments(const std::vector<Dispatch>& dispatched, std::uint64_t answers);
  warehouse_msgs::MissionStatus publishStatus(std::uint64_t answers = 0);
  /// States of our last answer's revision that show it not taken: the answer is sent again.
  void resendLostAnswer(const warehouse_msgs::VehicleStateArray& message);
  /// A truck order while running (service submit_order, topic orders): checked, kept, planned; or refused.
  warehouse_msgs::OrderResult submit(const warehouse_msgs::TruckOrder& order);
  bool onSubmitOrder(warehouse_msgs::SubmitOrder::Request& request, warehouse_msgs::SubmitOrder::Response& response);
  /// Dispatches with the live fleet at once (a submitted order, a vehicle back in service) and publishes the status.
  void dispatchNow();
  /// set_vehicle_service: a vehicle out of service or back (MissionPlanner::setInService); publishes the set.
  bool onSetVehicleService(warehouse_msgs::SetVehicleService::Request& request,
                           warehouse_msgs::SetVehicleService::Response& response);
  void onOrder(const ros::MessageEvent<const warehouse_msgs::TruckOrder>& event);
  /// The orders kept by a planner before this one, planned again in the same order (the same mission ids).
  void takeKeptOrders();
  /// An order accepted (now or by a planner before this one) into accepted_, not yet published.
  void noteAccepted(const SubmittedOrder& accepted, const std::vector<MissionId>& ids);

  PlannerNodeParams params_;
  ros::NodeHandle nh_;
  std::vector<TruckOrder> orders_;
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::unique_ptr<MissionPlanner> planner_;
  // Lock-step with the scheduler (warehouse_msgs/VehicleStateArray): revisions answered, events seen.
  std::uint64_t answered_ = 0;
  std::uint64_t events_seen_ = 0;  ///< seq of the last pallet event taken in: they come in order, a gap is a loss
  std::optional<warehouse_msgs::VehicleStateArray> pending_;
  /// Our last answer, both halves, as published.
  std::optional<std::pair<warehouse_msgs::AssignmentArray, warehouse_msgs::MissionStatus>> last_answer_;
  /// When the first vehicle states came, in ROS time and in wall time: the wait is over when both have run for
  /// fleet_wait_s. ROS time holds it under a simulator's paused clock; wall time when simulated time runs fast,
  /// since vehicles come online as their processes start and connect (at 12x, 5 s of ROS time was too short for
  /// four ODE vehicle stacks, and half the fleet got all the first missions).
  std::optional<std::pair<ros::Time, ros::WallTime>> first_states_;
  bool fleet_complete_ = false;
  std::set<MissionId> logged_undeliverable_;  ///< already logged with their reasons
  std::vector<SubmittedOrder> kept_;          ///< read from accepted_orders_file at start, planned with the graph
  warehouse_msgs::AcceptedOrders accepted_;   ///< every order accepted while running, as published (latched)
  ros::Subscriber graph_sub_, vehicles_sub_, events_sub_, orders_sub_;
  ros::Publisher assignments_pub_, status_pub_, accepted_pub_, results_pub_;
  ros::ServiceServer submit_srv_;
  ros::ServiceServer service_srv_;
  ros::Publisher out_of_service_pub_;  ///< vehicles_out_of_service, latched
  ros::ServiceClient record_client_;
};

}  // namespace mission_planner
