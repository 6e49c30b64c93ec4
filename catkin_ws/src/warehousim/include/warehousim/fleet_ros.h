#pragma once
/// warehousim as the fleet behind the GoTo port: one GoTo session per simulated vehicle, virtual
/// time advanced in lock-step, the independent monitor watching, and the run's figures published
/// and printed at the end.
///
/// Lock-step: the reports of an instant go out one at a time, in the order a batch run handles
/// them, each only once the control side has answered the one before: the scheduler's vehicle
/// states count it as taken in and count the commands this fleet has received, the planner has
/// answered the states' revision (PlannerSync), and a poll of every link has brought nothing new
/// (statesCaughtUp, lock_step.h). Time moves on only then, so decisions land on the instant that
/// caused them and the run takes the same decisions as the batch run for the same seed.
#include <goto_protocol/client.h>
#include <ros/ros.h>
#include <warehouse_model/lifelong_metrics.h>
#include <warehouse_model/run_metrics.h>
#include <warehouse_msgs/AcceptedOrders.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_msgs/WarehouseGraph.h>
#include <warehouse_params/fields.h>

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "warehousim/monitor.h"
#include "warehousim/sim_world.h"

namespace warehousim
{
/// Every parameter of the node, loaded in one place.
struct FleetNodeParams
{
  std::string scenario_dir;  ///< required: the orders, for the monitor (it trusts no planner)
  int vehicles = 0;          ///< 0: one per dock
  std::string host = "127.0.0.1";
  int port = 7373;  ///< the scheduler's GoTo port; 0: read it from port_param once the scheduler has set it
  std::string port_param = "/task_scheduler/bound_port";  ///< where a scheduler on port 0 publishes its port
  /// The GoTo keys the simulated vehicles prove their HELLOs with: exactly one of the two.
  /// fleet_key_file: the fleet key, each vehicle's derived from it for its id (the simulator plays
  /// every vehicle on the scheduler's host); key_dir: a directory of the vehicles' own keys,
  /// `<vehicle id>.key` each (`goto_key derive`), for a simulator that must not hold the fleet key.
  std::string fleet_key_file;
  std::string key_dir;
  goto_protocol::GotoKey fleet_key{};  ///< read from fleet_key_file by loadFleetNodeParams
  /// wall s the lock-step waits at most for the control side to answer before time goes on anyway
  /// (with a warning): a control side that stopped answering must not hang the simulation
  double sync_timeout_s = 10.0;
  double max_time_s = 36000.0;  ///< virtual s after which an unfinished run stops
  bool exit_when_done = true;   ///< shut down (ending a roslaunch whose node is required) after the report
  /// virtual s per wall s at most, to watch a run (rviz, a screenshot); 0: as fast as the lock-step goes. Only
  /// when time advances changes, not what happens: the run's figures are the same.
  double real_time_factor = 0.0;
  /// A lifelong run (truck orders keep arriving, e.g. from order_stream): it ends at this virtual time, not when the
  /// orders in so far are delivered, with its rates on lifelong_metrics. 0: a run of one order.
  double duration_s = 0.0;
  double warmup_s = -1.0;  ///< virtual s left out of the rates at the start; < 0: a sixth of duration_s
  SimParams sim;
};

/// Every parameter of the node once, by name (SimParams's by theirs): what loadFleetNodeParams reads, strictly.
template <typename P, typename Visit, warehouse_params::IsParams<P, FleetNodeParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("scenario_dir", p.scenario_dir);
  visit("vehicles", p.vehicles);
  visit("host", p.host);
  visit("port", p.port);
  visit("port_param", p.port_param);
  visit("fleet_key_file", p.fleet_key_file);
  visit("key_dir", p.key_dir);
  visit("sync_timeout_s", p.sync_timeout_s);
  visit("max_time_s", p.max_time_s);
  visit("exit_when_done", p.exit_when_done);
  visit("real_time_factor", p.real_time_factor);
  visit("duration_s", p.duration_s);
  visit("warmup_s", p.warmup_s);
  visitFields(p.sim, visit);
}

/// @throws std::invalid_argument naming the parameter that is missing or invalid (and the file, for the key)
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
  /// Truck orders the planner accepted while running: their pallets are ordered too (the monitor expects them, and
  /// the run is not over before they are delivered), numbered as the planner numbered them.
  void onAcceptedOrders(const warehouse_msgs::AcceptedOrders& message);
  /// A vehicle whose break= fault is due reports its FAULT (one per call); whether one did.
  bool breakDown();
  /// A vehicle whose restart= fault is due loses its session, or gets a new one (one per call); whether one did.
  bool restartBridge();
  /// Whether the scheduler's latest states are stamped before the current instant. A fault (a bridge down or
  /// back, a link cut or back, a FAULT) waits until they are not (true from restartBridge, cutLink and
  /// breakDown: time does not go on): the scheduler books a link going down at its own ROS time, and a /clock
  /// that reached it one step late made the waiting/offline split differ from the batch run's (des_restart,
  /// 1 run in 4 under load).
  bool schedulerClockBehind() const;
  /// A vehicle whose offline= fault is due loses its link, keeping its session, or gets it back and resumes
  /// (one per call); whether one did.
  bool cutLink();
  /// Whether the vehicle's link is cut now: its client is not polled, its reports are held, its commands wait.
  bool linkCut(std::size_t v) const { return cut_state_[v] == 1; }
  void onTick(const ros::WallTimerEvent& event);
  /// Opens one GoTo session per vehicle once the scheduler's port is known; whether they are open.
  bool connectFleet();
  /// The last vehicle states count every report sent and the planner has answered them.
  bool statesCaughtUp() const;
  /// The scheduler restarted and gave vehicle v a new session.
  void sessionLost(std::size_t v);
  /// For vehicles whose session was lost: the report count of the first states of the new session.
  void adoptReportCounts();
  /// Every link is up and has nothing unacknowledged.
  bool linksIdle() const;
  /// Whether the control side has answered (or the wait timed out, at wall time).
  bool answered(bool caught_up, double wall);
  void send(const SimEvent& event);
  /// Steps (a bounded number) until something happens or the run is over.
  void advance(double wall);
  void finish(const std::string& why);
  /// A lifelong run's figures at its end: printed and published on lifelong_metrics.
  void finishLifelong();

  FleetNodeParams params_;
  ros::NodeHandle nh_;
  mission_planner::MissionPlan orders_;
  std::size_t accepted_orders_ = 0;  ///< of the planner's accepted_orders, those in orders_
  /// Every order with its arrival (those of the files at 0, accepted ones when the planner accepted them).
  std::vector<warehouse_model::OrderRecord> order_records_;
  double idle_at_warmup_ = -1.0;  ///< the fleet's idle s (the scheduler's) when the warm-up ended; -1: not yet
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::unique_ptr<SimWorld> world_;
  std::unique_ptr<Monitor> monitor_;
  std::vector<goto_protocol::GotoKey> keys_;  ///< per vehicle, read once the fleet's size is known
  std::vector<std::unique_ptr<VehicleSession>> sessions_;
  warehouse_msgs::VehicleStateArray last_states_;
  warehouse_msgs::MissionStatus last_status_;       ///< the planner's: which missions it reported undeliverable
  std::vector<double> break_at_;                    ///< per vehicle, when it breaks down for good (faults), -1: never
  std::vector<char> broken_;                        ///< per vehicle, whether it has reported its FAULT
  std::vector<std::pair<double, double>> restart_;  ///< per vehicle, when its bridge is down (restart=), [from, until)
  std::vector<int> restarted_;                      ///< per vehicle: 0 before, 1 while its bridge is down, 2 after
  std::vector<std::pair<double, double>> cut_;      ///< per vehicle, when its link is cut (offline=), [from, until)
  std::vector<int> cut_state_;                      ///< per vehicle: 0 before, 1 while its link is cut, 2 after
  /// Per vehicle, its reports while its link is cut: they go once it is back, in order (the batch run's unsent).
  std::vector<std::vector<SimEvent>> held_;
  int port_ = 0;                     ///< the scheduler's GoTo port, once known
  std::deque<SimEvent> outbox_;      ///< reports of the current instant not yet sent
  std::vector<std::uint64_t> sent_;  ///< per vehicle, reports sent and not refused by the scheduler
  std::vector<char> resync_;         ///< per vehicle: its session was lost, sent_ waits for the new one's states
  std::vector<std::uint64_t> resync_after_;  ///< per vehicle: the latest states revision when it was lost
  double waiting_since_ = -1.0;              ///< wall time since when the lock-step waits; -1: it does not
  double paced_from_ = -1.0;                 ///< with real_time_factor: the wall time virtual time 0 is paced from
  std::string over_;                         ///< why the run is over, once it is (finished when the outbox is sent)
  bool done_ = false;
  ros::Subscriber graph_sub_, states_sub_, status_sub_, accepted_sub_;
  ros::Publisher metrics_pub_, clock_pub_, lifelong_pub_;
  ros::WallTimer tick_, exit_timer_;
};

}  // namespace warehousim
