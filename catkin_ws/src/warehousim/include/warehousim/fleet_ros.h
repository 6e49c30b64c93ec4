#pragma once
/// warehousim as the fleet behind the GoTo port: one GoTo session per simulated vehicle, virtual
/// time advanced in lock-step (a step is taken only when the scheduler has acknowledged every
/// report of the last one), the independent monitor watching, and the run's figures published
/// and printed at the end.
#include <ros/ros.h>
#include <task_scheduler/goto_client.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>

#include <memory>
#include <string>
#include <vector>

#include "warehousim/monitor.h"
#include "warehousim/run_metrics.h"
#include "warehousim/sim_world.h"

namespace warehousim
{
/// Every parameter of the node, loaded in one place.
struct FleetNodeParams
{
  std::string scenario_dir;  ///< required: the orders, for the monitor (it trusts no planner)
  int vehicles = 0;          ///< 0: one per dock
  std::string host = "127.0.0.1";
  int port = 7373;
  double settle_s = 0.05;       ///< wall s after a pallet event for the planner to answer before time goes on
  double owed_timeout_s = 2.0;  ///< wall s time waits at most for the planner to dispatch an idle vehicle
  /// wall s time waits at most, with every vehicle still, for the control side to send something:
  /// a loaded machine must not look like a deadlock, a real deadlock still shows after this
  double still_timeout_s = 10.0;
  double max_time_s = 36000.0;  ///< virtual s after which an unfinished run stops
  bool exit_when_done = true;   ///< shut down (ending a roslaunch whose node is required) after the report
  SimParams sim;
};

/// @throws std::invalid_argument naming the parameter that is missing or invalid
FleetNodeParams loadFleetNodeParams(const ros::NodeHandle& private_nh);

class FleetRos
{
public:
  FleetRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~FleetRos();

private:
  class VehicleSession;
  void onGraph(const warehouse_msgs::WarehouseGraph& message);
  void onVehicleStates(const warehouse_msgs::VehicleStateArray& message);
  void onMissionStatus(const warehouse_msgs::MissionStatus& message);
  /// Whether the planner still owes an idle vehicle a released mission (time must wait for it).
  bool plannerOwes() const;
  void onTick(const ros::WallTimerEvent& event);
  bool readyToStep(double wall) const;
  void finish(const std::string& why);

  FleetNodeParams params_;
  ros::NodeHandle nh_;
  mission_planner::MissionPlan orders_;
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::unique_ptr<SimWorld> world_;
  std::unique_ptr<Monitor> monitor_;
  std::vector<std::unique_ptr<VehicleSession>> sessions_;
  warehouse_msgs::VehicleStateArray last_states_;
  warehouse_msgs::MissionStatus last_status_;
  bool have_status_ = false;
  double owed_since_ = -1.0;   ///< wall time since when the planner owes a mission
  double still_since_ = -1.0;  ///< wall time since when every vehicle has nothing to do
  double hold_until_ = 0.0;    ///< wall time before which no step is taken
  bool done_ = false;
  ros::Subscriber graph_sub_, states_sub_, status_sub_;
  ros::Publisher metrics_pub_, clock_pub_;
  ros::WallTimer tick_, exit_timer_;
};

}  // namespace warehousim
