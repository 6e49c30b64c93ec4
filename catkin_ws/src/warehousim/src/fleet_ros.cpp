#include "warehousim/fleet_ros.h"

#include <map_processing/graph_conversion.h>
#include <rosgraph_msgs/Clock.h>
#include <warehouse_msgs/Metrics.h>

#include <chrono>
#include <stdexcept>

namespace warehousim
{
namespace
{
double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

/// One vehicle's GoTo session: commands go into the world, the world's reports go out.
class FleetRos::VehicleSession : public task_scheduler::GotoClientHandler
{
public:
  VehicleSession(SimWorld& world, std::size_t vehicle, const FleetNodeParams& params) : world_(world), vehicle_(vehicle)
  {
    task_scheduler::GotoClientOptions options;
    options.vehicle_id = world.vehicleName(vehicle);
    options.host = params.host;
    options.port = params.port;
    client_ = std::make_unique<task_scheduler::GotoClient>(options, *this);
  }
  void onGoto(std::uint64_t seq, const task_scheduler::MoveCommand& command) override
  {
    PathCommand path;
    path.target = static_cast<NodeId>(command.node);
    for (const task_scheduler::GotoPoint& p : command.path)
      path.path.push_back({p.x, p.y});
    path.stop = command.stop;
    path.ref = seq;
    world_.goTo(vehicle_, std::move(path));
  }
  void onLift(std::uint64_t seq, const task_scheduler::LiftCommand& command) override
  {
    world_.lift(vehicle_, command.up, seq);
  }
  void onNotice(const std::string& text) override { ROS_DEBUG_STREAM(world_.vehicleName(vehicle_) << ": " << text); }
  task_scheduler::GotoClient& client() { return *client_; }

private:
  SimWorld& world_;
  std::size_t vehicle_;
  std::unique_ptr<task_scheduler::GotoClient> client_;
};

FleetNodeParams loadFleetNodeParams(const ros::NodeHandle& private_nh)
{
  FleetNodeParams params;
  if (!private_nh.getParam("scenario_dir", params.scenario_dir) || params.scenario_dir.empty())
    throw std::invalid_argument(private_nh.resolveName("scenario_dir") + ": required parameter missing");
  private_nh.param("vehicles", params.vehicles, params.vehicles);
  private_nh.param("host", params.host, params.host);
  private_nh.param("port", params.port, params.port);
  private_nh.param("settle_s", params.settle_s, params.settle_s);
  private_nh.param("owed_timeout_s", params.owed_timeout_s, params.owed_timeout_s);
  private_nh.param("still_timeout_s", params.still_timeout_s, params.still_timeout_s);
  private_nh.param("max_time_s", params.max_time_s, params.max_time_s);
  private_nh.param("exit_when_done", params.exit_when_done, params.exit_when_done);
  SimParams& s = params.sim;
  private_nh.param("speed", s.speed, s.speed);
  private_nh.param("yaw_rate", s.yaw_rate, s.yaw_rate);
  private_nh.param("lift_up_s", s.lift_up_s, s.lift_up_s);
  private_nh.param("lift_down_s", s.lift_down_s, s.lift_down_s);
  private_nh.param("production_delay_s", s.production_delay_s, s.production_delay_s);
  private_nh.param("deadlock_timeout_s", s.deadlock_timeout_s, s.deadlock_timeout_s);
  private_nh.param("step_s", s.step_s, s.step_s);
  std::string invalid = s.validate();
  if (invalid.empty() && params.vehicles < 0)
    invalid = "vehicles: must be >= 0";
  if (invalid.empty() && !(params.settle_s >= 0.0))
    invalid = "settle_s: must be >= 0";
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

FleetRos::FleetRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadFleetNodeParams(private_nh)), nh_(nh)
{
  orders_ = mission_planner::makeMissions(mission_planner::readScenario(params_.scenario_dir));
  metrics_pub_ = nh.advertise<warehouse_msgs::Metrics>("metrics", 1, true);
  // Virtual time is the ROS time of the whole graph (use_sim_time), so the scheduler's figures are in it too.
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 16);
  graph_sub_ = nh.subscribe("warehouse_graph", 1, &FleetRos::onGraph, this);
  states_sub_ = nh.subscribe("vehicle_states", 16, &FleetRos::onVehicleStates, this);
  status_sub_ = nh.subscribe("mission_status", 16, &FleetRos::onMissionStatus, this);
}

FleetRos::~FleetRos() = default;

void FleetRos::onGraph(const warehouse_msgs::WarehouseGraph& message)
{
  if (world_)
    return;
  graph_ = std::make_unique<map_processing::LaneGraph>(map_processing::fromMessage(message));
  const std::size_t count = params_.vehicles > 0 ? static_cast<std::size_t>(params_.vehicles)
                                                 : graph_->stations(map_processing::NodeKind::Dock).size();
  world_ = std::make_unique<SimWorld>(*graph_, params_.sim, count);
  monitor_ = std::make_unique<Monitor>(orders_, params_.sim.deadlock_timeout_s);
  for (std::size_t v = 0; v < count; ++v)
    sessions_.push_back(std::make_unique<VehicleSession>(*world_, v, params_));
  tick_ = nh_.createWallTimer(ros::WallDuration(0.001), &FleetRos::onTick, this);
  ROS_INFO_STREAM("warehousim: " << count << " vehicles connecting to " << params_.host << ":" << params_.port);
}

void FleetRos::onVehicleStates(const warehouse_msgs::VehicleStateArray& message)
{
  last_states_ = message;
}

void FleetRos::onMissionStatus(const warehouse_msgs::MissionStatus& message)
{
  last_status_ = message;
  have_status_ = true;
}

bool FleetRos::plannerOwes() const
{
  if (!have_status_)
    return true;  // the control side is still starting
  if (last_status_.assignable == 0)
    return false;
  // Our vehicles are all connected when time moves, so an OFFLINE state is only stale news.
  for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
    if (state.mission_id < 0)
      return true;
  return last_states_.vehicles.empty();
}

bool FleetRos::readyToStep(double wall) const
{
  if (wall < hold_until_)
    return false;
  // Virtual time waits (a bounded while, in wall time) for the planner to dispatch idle vehicles.
  if (plannerOwes() && owed_since_ >= 0.0 && wall - owed_since_ < params_.owed_timeout_s)
    return false;
  // Nobody has anything to do: time would only run ahead of a slow control side.
  if (still_since_ >= 0.0 && wall - still_since_ < params_.still_timeout_s)
    return false;
  for (const auto& session : sessions_)
    if (!session->client().connected() || session->client().unacknowledged() > 0)
      return false;
  return true;
}

void FleetRos::onTick(const ros::WallTimerEvent&)
{
  if (done_)
    return;
  const double wall = steadyNow();
  for (const auto& session : sessions_)
    session->client().poll(wall);
  if (!plannerOwes())
    owed_since_ = -1.0;
  else if (owed_since_ < 0.0)
    owed_since_ = wall;
  bool all_still = true;
  for (std::size_t v = 0; v < world_->vehicleCount() && all_still; ++v)
    all_still = world_->still(v);
  if (!all_still)
    still_since_ = -1.0;
  else if (still_since_ < 0.0)
    still_since_ = wall;
  // Lock-step: take steps until something happens that the scheduler must answer.
  for (int k = 0; k < 200 && readyToStep(wall); ++k)
  {
    const std::vector<SimEvent> events = world_->step();
    rosgraph_msgs::Clock clock;
    clock.clock.fromSec(world_->now());
    clock_pub_.publish(clock);
    for (const SimEvent& event : events)
    {
      task_scheduler::GotoClient& client = sessions_[event.vehicle]->client();
      if (event.kind == SimEvent::Kind::Arrived)
        client.sendArrived({event.ref, event.node});
      else
      {
        client.sendLifted({event.ref, event.ok, event.reason});
        hold_until_ = wall + params_.settle_s;  // pallet events travel through the planner
      }
    }
    const bool ordered_all = world_->deliveries().size() >= orders_.missions.size();
    monitor_->check(*world_, !ordered_all);
    if (ordered_all)
      return finish("every pallet delivered");
    if (monitor_->deadlocks() > 0)
      return finish("deadlock");
    if (world_->now() > params_.max_time_s)
      return finish("time limit");
    if (!events.empty())
      break;
  }
}

void FleetRos::finish(const std::string& why)
{
  done_ = true;
  monitor_->finish(*world_);
  RunMetrics m;
  m.time_s = world_->deliveries().empty() ? world_->now() : world_->deliveries().back().time;
  m.pallets = static_cast<int>(world_->deliveries().size());
  for (std::size_t v = 0; v < world_->vehicleCount(); ++v)
    m.distance_m += world_->distance(v);
  const double n = static_cast<double>(world_->vehicleCount());
  for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
    if (m.time_s > 0)
    {
      m.idle_pct += 100.0 * state.idle_s / m.time_s / n;
      m.waiting_pct += 100.0 * state.waiting_s / m.time_s / n;
    }
  m.deadlocks = monitor_->deadlocks();
  m.collisions = monitor_->collisions();
  m.order_violations = monitor_->orderViolations();
  m.lost_or_duplicated = monitor_->lostOrDuplicated();
  m.lb_s = timeLowerBound(*graph_, orders_, params_.sim, world_->vehicleCount());
  m.loading = loadingSequences(world_->deliveries(), orders_);
  for (const std::string& line : monitor_->report())
    ROS_ERROR_STREAM("warehousim: " << line);
  ROS_INFO_STREAM("warehousim: " << why);
  std::printf("%s\n", metricsLine(m).c_str());
  for (const auto& [truck, sequence] : m.loading)
    std::printf("%s: %s\n", truck.c_str(), sequence.c_str());
  std::fflush(stdout);

  warehouse_msgs::Metrics metrics;
  metrics.header.stamp = ros::Time::now();
  metrics.distance_m = m.distance_m;
  metrics.time_s = m.time_s;
  metrics.pallets = static_cast<std::uint32_t>(m.pallets);
  metrics.pallets_ordered = static_cast<std::uint32_t>(orders_.missions.size());
  metrics.idle_pct = m.idle_pct;
  metrics.waiting_pct = m.waiting_pct;
  metrics.deadlocks = static_cast<std::uint32_t>(m.deadlocks);
  metrics.collisions = static_cast<std::uint32_t>(m.collisions);
  metrics.order_violations = static_cast<std::uint32_t>(m.order_violations + m.lost_or_duplicated);
  metrics.lb_s = m.lb_s;
  metrics.complete = m.pallets == static_cast<int>(orders_.missions.size()) && monitor_->clean();
  metrics_pub_.publish(metrics);
  if (params_.exit_when_done)  // a moment for the latched figures to reach recorders and listeners
    exit_timer_ = nh_.createWallTimer(
      ros::WallDuration(1.0), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
}

}  // namespace warehousim
