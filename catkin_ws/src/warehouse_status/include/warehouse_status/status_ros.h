#pragma once
/// The thin node: the other modules' messages into WarehouseState; status, live metrics and
/// markers out; the headless progress line; the report at completion.
#include <ros/ros.h>
#include <warehouse_msgs/AcceptedOrders.h>
#include <warehouse_msgs/AssignmentArray.h>
#include <warehouse_msgs/CollisionEvent.h>
#include <warehouse_msgs/Metrics.h>
#include <warehouse_msgs/MissionList.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>
#include <warehouse_msgs/WarehouseStatus.h>

#include <string>

#include "warehouse_status/status_params.h"
#include "warehouse_status/warehouse_state.h"

namespace warehouse_status
{
struct StatusNodeParams
{
  StatusParams status;
  bool headless = true;                ///< print the progress line
  bool exit_when_done = false;         ///< shut down (ending a roslaunch whose node is required) after the report
  std::string report_name = "report";  ///< <report_dir>/<report_name>.yaml and .md
  /// The truck orders (as mission_planner and warehousim read them); published latched on
  /// warehouse_status/missions. Empty: the missions come from that topic (another instance, a bag).
  std::string scenario_dir;
  /// A lifelong run (truck orders keep arriving, e.g. from order_stream): it ends at this simulated time, not when
  /// the orders in so far are done, with its rates (LifelongMetrics on status_lifelong). 0: a run of one order.
  double duration_s = 0.0;
  double warmup_s = -1.0;  ///< s left out of the rates at the start; < 0: a sixth of duration_s
};

/// Every parameter of the node once (StatusParams's by theirs).
template <typename P, typename Visit, warehouse_params::IsParams<P, StatusNodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visitFields(p.status, visit);
  visit("headless", p.headless);
  visit("exit_when_done", p.exit_when_done);
  visit("report_name", p.report_name);
  visit("scenario_dir", p.scenario_dir);
  visit("duration_s", p.duration_s);
  visit("warmup_s", p.warmup_s);
}

/// Reads ~ parameters, strictly (warehouse_params). @throws std::invalid_argument naming the parameter.
StatusNodeParams loadStatusNodeParams(const ros::NodeHandle& private_nh);

warehouse_msgs::Metrics toMessage(const LiveMetrics& live, const ros::Time& stamp);
warehouse_msgs::WarehouseStatus toMessage(const WarehouseState& state, const ros::Time& stamp);

class StatusRos
{
public:
  StatusRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~StatusRos();

private:
  void warnIf(const std::string& warning);
  void onGraph(const warehouse_msgs::WarehouseGraph& message);
  void onMissions(const warehouse_msgs::MissionList& message);
  void onAssignments(const warehouse_msgs::AssignmentArray& message);
  void onMissionStatus(const warehouse_msgs::MissionStatus& message);
  void onVehicleStates(const warehouse_msgs::VehicleStateArray& message);
  void onPalletEvent(const warehouse_msgs::PalletEvent& message);
  void onCollision(const warehouse_msgs::CollisionEvent& message);
  void onAcceptedOrders(const warehouse_msgs::AcceptedOrders& message);
  void onPublish(const ros::WallTimerEvent&);
  void onProgress(const ros::WallTimerEvent&);
  void report();

  StatusNodeParams params_;
  WarehouseState state_;
  ros::Publisher status_pub_, metrics_pub_, markers_pub_, missions_pub_, lifelong_pub_;
  ros::Subscriber missions_sub_, graph_sub_, assignments_sub_, status_sub_, states_sub_, events_sub_, collisions_sub_,
    accepted_sub_;
  std::size_t accepted_orders_ = 0;  ///< of the planner's accepted_orders, how many are in the state
  ros::NodeHandle nh_;
  ros::WallTimer publish_timer_, progress_timer_, exit_timer_;
  double progress_sim_ = 0.0;
  double progress_wall_ = -1.0;
  std::string reported_;  ///< the metrics row last reported
};

}  // namespace warehouse_status
