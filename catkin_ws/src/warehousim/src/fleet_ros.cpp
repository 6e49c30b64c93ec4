#include "warehousim/fleet_ros.h"

#include "warehousim/lock_step.h"
#include "warehousim/vehicle_faults.h"

#include <map_processing/graph_conversion.h>
#include <mission_planner/truck_order.h>
#include <rosgraph_msgs/Clock.h>
#include <warehouse_model/lower_bound.h>
#include <warehouse_model/metrics_conversion.h>
#include <warehouse_msgs/Metrics.h>
#include <warehouse_params/ros_source.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

namespace warehousim
{
/// One vehicle's GoTo session: commands go into the world, the world's reports go out.
class FleetRos::VehicleSession : public goto_protocol::GotoClientHandler
{
public:
  VehicleSession(SimWorld& world, const map_processing::LaneGraph& graph, std::size_t vehicle,
                 const FleetNodeParams& params, const goto_protocol::GotoKey& key, int port)
    : world_(world), graph_(graph), vehicle_(vehicle)
  {
    goto_protocol::GotoClientOptions options;
    options.vehicle_id = world.vehicleName(vehicle);
    options.host = params.host;
    options.port = port;
    options.key = key;
    client_ = std::make_unique<goto_protocol::GotoClient>(options, *this);
  }
  /// The client first, while this handler is whole: closing the link may still call it.
  ~VehicleSession() override { client_.reset(); }
  void onGoto(std::uint64_t seq, const goto_protocol::MoveCommand& command) override
  {
    ++commands_;
    if (command.node >= graph_.nodes().size())
    {
      // A scheduler's number must not crash the fleet: the command is not done, and never reported.
      ROS_ERROR_STREAM("warehousim: " << world_.vehicleName(vehicle_) << ": GOTO " << seq << " names node "
                                      << command.node << ", not a node of the lane graph: ignored");
      return;
    }
    PathCommand path;
    path.target = static_cast<NodeId>(command.node);
    for (const goto_protocol::GotoPoint& p : command.path)
      path.path.push_back({p.x, p.y});
    path.stop = command.stop;
    path.ref = seq;
    world_.goTo(vehicle_, std::move(path));
  }
  void onLift(std::uint64_t seq, const goto_protocol::LiftCommand& command) override
  {
    ++commands_;
    world_.lift(vehicle_, command.up, seq);
  }
  void onPeerError(std::uint64_t ref, const std::string& reason) override
  {
    if (reports_.erase(ref) == 0)
      return;
    // The scheduler did not take the report in, so its states will never count it. Once the ERROR
    // is in, the lock-step waits no longer for it; the run is no longer the batch run, hence loud.
    ++refused_;
    ROS_ERROR_STREAM("warehousim: " << world_.vehicleName(vehicle_) << ": the scheduler refused report " << ref << ": "
                                    << reason);
  }
  void onConnected(bool resumed) override
  {
    if (!resumed)
      reports_.clear();  // a new session numbers afresh; the old one's reports were dropped
    if (!resumed && established_ > 0)
    {
      // The scheduler forgot the old session (it restarted): the vehicle stops and forgets its commands, as a
      // real one does (goto_bridge); the scheduler sends what is under way again.
      world_.restart(vehicle_);
      lost_session_ = true;
    }
    ++established_;
  }
  void onRefused(const std::string& reason) override
  {
    // E.g. a key other than the scheduler's: the client retries with back-off (one line per
    // attempt), but the run cannot start. Not throttled: ROS time stands still until it does.
    ROS_ERROR_STREAM("warehousim: " << world_.vehicleName(vehicle_) << ": HELLO refused: " << reason);
  }
  void onNotice(const std::string& text) override { ROS_DEBUG_STREAM(world_.vehicleName(vehicle_) << ": " << text); }
  goto_protocol::GotoClient& client() { return *client_; }
  /// Notes the seq of a report sent, for a refusal to name it.
  void sent(std::uint64_t seq) { reports_.insert(seq); }
  /// Commands received since the last call.
  std::size_t takeCommands() { return std::exchange(commands_, 0); }
  /// Reports the scheduler refused since the last call.
  std::size_t takeRefused() { return std::exchange(refused_, 0); }
  /// Whether a session was lost (the scheduler restarted) since the last call.
  bool takeLostSession() { return std::exchange(lost_session_, false); }

private:
  SimWorld& world_;
  const map_processing::LaneGraph& graph_;
  std::size_t vehicle_;
  std::size_t commands_ = 0;
  std::size_t refused_ = 0;
  std::size_t established_ = 0;  ///< sessions established
  bool lost_session_ = false;
  std::set<std::uint64_t> reports_;  ///< seqs of the reports sent in this session
  std::unique_ptr<goto_protocol::GotoClient> client_;
};

FleetNodeParams loadFleetNodeParams(const ros::NodeHandle& private_nh)
{
  FleetNodeParams params;
  // Every field, SimParams's (config/default.yaml's) too, strictly: a key set here and read by no field is an error
  // (seed, the footprint, following_gap and turn_threshold were once set in the yaml and read nowhere).
  warehouse_params::readStrictly(private_nh, params, {});
  if (params.scenario_dir.empty())
    throw std::invalid_argument(private_nh.resolveName("scenario_dir") + ": required parameter missing");
  std::string invalid = params.sim.validate();
  if (invalid.empty() && params.vehicles < 0)
    invalid = "vehicles: must be >= 0";
  if (invalid.empty() && (params.port < 0 || params.port > 65535))
    invalid = "port: must be in 0..65535 (0: read from port_param)";
  if (invalid.empty() && params.port == 0 && params.port_param.empty())
    invalid = "port_param: needed with port 0";
  if (invalid.empty() && !(params.real_time_factor >= 0.0 && std::isfinite(params.real_time_factor)))
    invalid = "real_time_factor: must be a finite number >= 0 (0: as fast as it goes)";
  if (invalid.empty() && !(params.sync_timeout_s > 0.0))
    invalid = "sync_timeout_s: must be > 0";
  if (invalid.empty())
    invalid = warehouse_model::settleLifelongWindow(params.duration_s, params.warmup_s);
  if (invalid.empty() && params.fleet_key_file.empty() == params.key_dir.empty())
    invalid = params.key_dir.empty() ? "fleet_key_file: required (the GoTo fleet key the scheduler holds), or key_dir"
                                     : "fleet_key_file: give fleet_key_file or key_dir, not both";
  if (invalid.empty() && !params.fleet_key_file.empty())
    invalid = goto_protocol::loadKeyParameter("fleet_key_file", params.fleet_key_file, params.fleet_key);
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

FleetRos::FleetRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadFleetNodeParams(private_nh)), nh_(nh)
{
  orders_ = mission_planner::makeMissions(mission_planner::readScenario(params_.scenario_dir));
  metrics_pub_ = nh.advertise<warehouse_msgs::Metrics>("metrics", 1, true);
  if (params_.duration_s > 0.0)
    lifelong_pub_ = nh.advertise<warehouse_msgs::LifelongMetrics>("lifelong_metrics", 1, true);
  for (const auto& [truck, groups] : orders_.groups)  // each order file: one order, there at the start
  {
    warehouse_model::OrderRecord& record = order_records_.emplace_back();
    for (const mission_planner::LoadingGroup& group : groups)
      record.missions.insert(record.missions.end(), group.missions.begin(), group.missions.end());
  }
  // Virtual time is the ROS time of the whole graph (use_sim_time), so the scheduler's figures are in it too.
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 16);
  graph_sub_ = nh.subscribe("warehouse_graph", 1, &FleetRos::onGraph, this);
  states_sub_ = nh.subscribe("vehicle_states", 64, &FleetRos::onVehicleStates, this);
  status_sub_ = nh.subscribe("mission_status", 16, &FleetRos::onMissionStatus, this);
  accepted_sub_ = nh.subscribe("accepted_orders", 1, &FleetRos::onAcceptedOrders, this);
}

void FleetRos::onAcceptedOrders(const warehouse_msgs::AcceptedOrders& message)
{
  for (; accepted_orders_ < message.orders.size(); ++accepted_orders_)
  {
    const warehouse_msgs::TruckOrder& order = message.orders[accepted_orders_];
    std::vector<mission_planner::MissionId> ids;
    try
    {
      ids = mission_planner::appendMissions(
        orders_, mission_planner::parseTruckOrder(order.xml, order.source, std::numeric_limits<int>::max()));
    }
    catch (const std::exception& e)  // the planner accepted it: a planner that parses otherwise
    {
      ROS_ERROR_STREAM("warehousim: an order the planner accepted does not parse here, left out: " << e.what());
      continue;
    }
    if (accepted_orders_ < message.first_mission.size() && !ids.empty() &&
        static_cast<std::uint32_t>(ids.front()) != message.first_mission[accepted_orders_])
      ROS_ERROR_STREAM("warehousim: the planner numbers the missions of "
                       << order.source << " from " << message.first_mission[accepted_orders_] << ", this monitor from "
                       << ids.front() << ": do both read the same order files?");
    ROS_INFO_STREAM("warehousim: " << ids.size() << " more pallets ordered (" << order.source << ")");
    const double arrived = accepted_orders_ < message.accepted_s.size() ? message.accepted_s[accepted_orders_]
                                                                        : message.header.stamp.toSec();
    order_records_.push_back({arrived, std::vector<int>(ids.begin(), ids.end())});
  }
  if (monitor_)
    monitor_->extend(orders_);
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
  const map_processing::VehicleFootprint& lanes = graph_->footprint();
  const SimParams& sim = params_.sim;
  const double length = std::max(sim.vehicle_length, sim.load_length);
  const double width = std::max(sim.vehicle_width, sim.load_width);
  if (length > lanes.length() + 1e-9 || width > lanes.width() + 1e-9)
    ROS_WARN_STREAM("warehousim: the lanes were built for a "
                    << lanes.length() << " x " << lanes.width()
                    << " m footprint, the simulated vehicles with their load are " << length << " x " << width
                    << " m: they may touch (give map_processing the same "
                       "load_length and load_width)");
  const std::string motion = graph_->motion().differences(sim.motion());
  if (!motion.empty())
    ROS_WARN_STREAM("warehousim: the control side plans with another motion than these vehicles have ("
                    << motion
                    << ", the graph's against the world's): its timed plans will run early or late (give "
                       "map_processing this world's, control.launch's motion_file)");
  for (std::size_t v = 0; v < count; ++v)
  {
    const std::string name = world_->vehicleName(v);
    if (params_.key_dir.empty())
    {
      keys_.push_back(goto_protocol::deriveVehicleKey(params_.fleet_key, name));
      continue;
    }
    try
    {
      keys_.push_back(goto_protocol::loadKeyFile(params_.key_dir + "/" + name + ".key"));
    }
    catch (const std::exception& e)  // out of ros::spin(): the node stops with this
    {
      throw std::invalid_argument(ros::this_node::getName() + "/key_dir: " + e.what());
    }
  }
  monitor_ = std::make_unique<Monitor>(orders_, params_.sim.deadlock_timeout_s);
  sent_.assign(count, 0);
  break_at_.assign(count, -1.0);
  broken_.assign(count, 0);
  restart_.assign(count, {0.0, 0.0});
  restarted_.assign(count, 0);
  cut_.assign(count, {0.0, 0.0});
  cut_state_.assign(count, 0);
  held_.assign(count, {});
  resync_.assign(count, 0);
  resync_after_.assign(count, 0);
  for (const VehicleFault& fault : parseFaults(params_.sim.faults, count))
  {
    if (fault.offline_s > 0.0)
      cut_[fault.vehicle] = {fault.offline_at, fault.offline_at + fault.offline_s};
    if (fault.break_at >= 0.0)
      break_at_[fault.vehicle] = fault.break_at;
    if (fault.restart_s > 0.0)
      restart_[fault.vehicle] = {fault.restart_at, fault.restart_at + fault.restart_s};
  }
  tick_ = nh_.createWallTimer(ros::WallDuration(0.001), &FleetRos::onTick, this);
}

bool FleetRos::connectFleet()
{
  if (!sessions_.empty())
    return true;
  int port = params_.port;
  // Cached: asked of the master once, then updated by it, so polling it every tick costs nothing.
  if (port == 0 && (!ros::param::getCached(params_.port_param, port) || port < 1 || port > 65535))
    return false;
  port_ = port;
  for (std::size_t v = 0; v < world_->vehicleCount(); ++v)
    sessions_.push_back(std::make_unique<VehicleSession>(*world_, *graph_, v, params_, keys_[v], port));
  ROS_INFO_STREAM("warehousim: " << sessions_.size() << " vehicles connecting to " << params_.host << ":" << port);
  return true;
}

void FleetRos::onVehicleStates(const warehouse_msgs::VehicleStateArray& message)
{
  last_states_ = message;
}

void FleetRos::onMissionStatus(const warehouse_msgs::MissionStatus& message)
{
  const std::uint64_t answers = last_status_.answers;
  last_status_ = message;
  if (message.answers == 0)  // unnumbered (the planner took an order while running): it answers no states
    last_status_.answers = answers;
  if (monitor_)
    for (std::uint32_t id : message.undeliverable_ids)
      monitor_->reported(static_cast<mission_planner::MissionId>(id));
}

bool FleetRos::schedulerClockBehind() const
{
  return last_states_.header.stamp.toSec() < world_->now() - 1e-9;
}

bool FleetRos::restartBridge()
{
  for (std::size_t v = 0; v < sessions_.size(); ++v)
  {
    const auto [from, until] = restart_[v];
    if (until <= 0.0)
      continue;
    if (restarted_[v] == 0 && world_->now() >= from - 1e-9)
    {
      if (schedulerClockBehind())
        return true;
      // Its process dies: the connection closes and the vehicle forgets what it had not finished.
      restarted_[v] = 1;
      world_->restart(v);
      sessions_[v].reset();
      ROS_WARN_STREAM("warehousim: " << world_->vehicleName(v) << ": its bridge is down until t=" << until << " s");
      return true;
    }
    if (restarted_[v] == 1 && world_->now() >= until - 1e-9)
    {
      if (schedulerClockBehind())
        return true;
      // Back, with a new session: the scheduler sends what is under way again.
      restarted_[v] = 2;
      sessions_[v] = std::make_unique<VehicleSession>(*world_, *graph_, v, params_, keys_[v], port_);
      return true;
    }
  }
  return false;
}

bool FleetRos::cutLink()
{
  for (std::size_t v = 0; v < sessions_.size(); ++v)
  {
    const auto [from, until] = cut_[v];
    if (until <= 0.0 || !sessions_[v])
      continue;
    if (cut_state_[v] == 0 && world_->now() >= from - 1e-9)
    {
      if (schedulerClockBehind())
        return true;
      // The connection breaks; the vehicle keeps its session and its commands, and goes on with them. Its client
      // is not polled until the link is back, so it does not reconnect before.
      cut_state_[v] = 1;
      sessions_[v]->client().disconnect("link cut (faults parameter)");
      ROS_WARN_STREAM("warehousim: " << world_->vehicleName(v) << ": its link is cut until t=" << until << " s");
      return true;
    }
    if (cut_state_[v] == 1 && world_->now() >= until - 1e-9)
    {
      if (schedulerClockBehind())
        return true;
      // Back: the client reconnects and resumes the session (the scheduler sends what it could not), then the
      // reports held meanwhile go, in order.
      cut_state_[v] = 2;
      outbox_.insert(outbox_.end(), held_[v].begin(), held_[v].end());
      held_[v].clear();
      return true;
    }
  }
  return false;
}

bool FleetRos::breakDown()
{
  for (std::size_t v = 0; v < sessions_.size(); ++v)
    if (sessions_[v] && break_at_[v] >= 0.0 && !broken_[v] && world_->now() >= break_at_[v] - 1e-9)
    {
      if (schedulerClockBehind())
        return true;
      // The world stops it for good (SimWorld); it says so, as a real vehicle would.
      broken_[v] = 1;
      std::string error;
      if (sessions_[v]->client().sendFault({"broken", "broken down (faults parameter)"}, &error) == 0)
        ROS_ERROR_STREAM("warehousim: " << world_->vehicleName(v) << ": FAULT not sent: " << error);
      return true;
    }
  return false;
}

void FleetRos::sessionLost(std::size_t v)
{
  // Its reports not yet sent are of commands the new session does not have; of those sent, the scheduler that
  // died had taken in some. Its successor's first states that show the new session say how many: they are
  // numbered after every state seen so far (the successor replayed the revisions of the one that died, and
  // took the vehicles offline since), and show the vehicle online again.
  outbox_.erase(std::remove_if(outbox_.begin(), outbox_.end(), [&](const SimEvent& e) { return e.vehicle == v; }),
                outbox_.end());
  held_[v].clear();
  resync_[v] = 1;
  resync_after_[v] = last_states_.revision;
  ROS_WARN_STREAM("warehousim: " << world_->vehicleName(v)
                                 << ": the scheduler started a new session (it restarted): commands dropped");
}

void FleetRos::adoptReportCounts()
{
  for (std::size_t v = 0; v < sessions_.size(); ++v)
  {
    if (!resync_[v] || last_states_.revision <= resync_after_[v])
      continue;
    // Its bridge may have gone down since (restart=): then the successor's states count what it took in, offline.
    const bool down = !sessions_[v];
    if (!down && !sessions_[v]->client().connected())
      continue;
    for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
      if (state.vehicle == world_->vehicleName(v) && (down || state.state != warehouse_msgs::VehicleState::OFFLINE))
      {
        sent_[v] = state.reports;
        resync_[v] = 0;
      }
  }
}

bool FleetRos::statesCaughtUp() const
{
  if (std::any_of(resync_.begin(), resync_.end(), [](char pending) { return pending != 0; }))
    return false;  // states of the scheduler that died, or of its successor before the new session

  StatesView states{last_states_.revision, last_states_.answered, last_status_.answers, {}};
  for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
    states.vehicles.push_back({state.vehicle, state.reports, state.commands,
                               state.state != warehouse_msgs::VehicleState::OFFLINE,
                               state.state == warehouse_msgs::VehicleState::FAULT});
  std::vector<LinkView> links;
  for (std::size_t v = 0; v < sessions_.size(); ++v)
  {
    if (!sessions_[v] || linkCut(v))  // its bridge is down, or its link cut
    {
      links.push_back({world_->vehicleName(v), sent_[v], 0, false, broken_[v] != 0, true});
      continue;
    }
    const goto_protocol::GotoClient& client = sessions_[v]->client();
    links.push_back({world_->vehicleName(v), sent_[v], client.commandsReceived(), client.connected(), broken_[v] != 0});
  }
  return warehousim::statesCaughtUp(states, links);
}

bool FleetRos::linksIdle() const
{
  for (std::size_t v = 0; v < sessions_.size(); ++v)
    if (sessions_[v] && !linkCut(v) &&
        (!sessions_[v]->client().connected() || sessions_[v]->client().unacknowledged() > 0))
      return false;
  return true;
}

bool FleetRos::answered(bool caught_up, double wall)
{
  if (caught_up)
  {
    waiting_since_ = -1.0;
    return true;
  }
  if (waiting_since_ < 0.0)
    waiting_since_ = wall;
  if (wall - waiting_since_ < params_.sync_timeout_s)
    return false;
  ROS_WARN_STREAM("warehousim: the control side has not answered for "
                  << params_.sync_timeout_s << " s at t=" << world_->now() << " s; time goes on");
  waiting_since_ = -1.0;
  return true;
}

void FleetRos::send(const SimEvent& event)
{
  if (linkCut(event.vehicle))
  {
    held_[event.vehicle].push_back(event);
    return;
  }
  if (!sessions_[event.vehicle])
  {
    ROS_ERROR_STREAM("warehousim: " << world_->vehicleName(event.vehicle) << " reported with its bridge down: dropped");
    return;
  }
  VehicleSession& session = *sessions_[event.vehicle];
  ++sent_[event.vehicle];
  if (event.kind == SimEvent::Kind::Arrived)
    session.sent(session.client().sendArrived({event.ref, event.node, world_->now()}));
  else
    session.sent(session.client().sendLifted({event.ref, event.ok, event.reason, world_->now()}));
}

void FleetRos::onTick(const ros::WallTimerEvent&)
{
  if (done_ || !connectFleet())
    return;
  const double wall = ros::SteadyTime::now().toSec();
  // The states are compared with the links as this poll left them: the commands they count must
  // all be in, and a connection the poll completed must show in them too.
  std::size_t commands = 0;
  for (std::size_t v = 0; v < sessions_.size(); ++v)
  {
    if (!sessions_[v] || linkCut(v))
      continue;
    sessions_[v]->client().poll(wall);
    commands += sessions_[v]->takeCommands();
    sent_[v] -= sessions_[v]->takeRefused();
    if (sessions_[v]->takeLostSession())
      sessionLost(v);
  }
  adoptReportCounts();
  if (!linksIdle() || commands > 0 || !answered(statesCaughtUp(), wall))
    return;
  if (!outbox_.empty())
  {
    send(outbox_.front());
    outbox_.pop_front();
    return;
  }
  if (!over_.empty())
    return finish(over_);
  advance(wall);
}

void FleetRos::advance(double wall)
{
  if (params_.real_time_factor > 0.0 && paced_from_ < 0.0)
    paced_from_ = wall - world_->now() / params_.real_time_factor;
  for (int k = 0; k < 200; ++k)
  {
    if (params_.real_time_factor > 0.0 && world_->now() >= (wall - paced_from_) * params_.real_time_factor)
      return;  // ahead of the pace: the next tick goes on
    if (restartBridge() || cutLink() || breakDown())
      return;  // the control side takes it in before time goes on (as in the batch run)
    const std::vector<SimEvent> events = world_->step();
    rosgraph_msgs::Clock clock;
    clock.clock.fromSec(world_->now());
    clock_pub_.publish(clock);
    outbox_.insert(outbox_.end(), events.begin(), events.end());
    // Missions the planner reported undeliverable (after breakdowns) are finished too.
    const bool ordered_all =
      world_->deliveries().size() + last_status_.undeliverable_ids.size() >= orders_.missions.size();
    monitor_->check(*world_, !ordered_all);
    const bool lifelong = params_.duration_s > 0.0;
    if (lifelong && idle_at_warmup_ < 0.0 && world_->now() >= params_.warmup_s)
    {
      idle_at_warmup_ = 0.0;
      for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
        idle_at_warmup_ += state.idle_s;
    }
    if (lifelong && world_->now() >= params_.duration_s)
      over_ = "the run's duration reached";
    else if (!lifelong && ordered_all)
      over_ = last_status_.undeliverable_ids.empty() ? "every pallet delivered" : "every pallet delivered or reported";
    else if (monitor_->deadlocks() > 0)
      over_ = "deadlock";
    else if (world_->now() > params_.max_time_s)
      over_ = "time limit";
    if (!over_.empty() || !events.empty())
      return;
  }
}

void FleetRos::finishLifelong()
{
  // Which order each pallet filled, counted at the trucks as the monitor counts them (not from the control side).
  const std::set<int> given_up(last_status_.undeliverable_ids.begin(), last_status_.undeliverable_ids.end());
  const std::map<int, double> delivered =
    warehouse_model::deliveredByLoadingOrder(world_->deliveries(), orders_, given_up);
  double idle = 0.0;
  for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
    idle += state.idle_s;
  const warehouse_model::LifelongMetrics figures =
    warehouse_model::lifelongMetrics(order_records_, delivered, params_.warmup_s, world_->now(),
                                     idle - std::max(idle_at_warmup_, 0.0), world_->vehicleCount());
  std::printf("%s\n", warehouse_model::lifelongLine(figures).c_str());
  warehouse_msgs::LifelongMetrics message = warehouse_model::toMessage(figures);
  message.header.stamp = ros::Time::now();
  message.final = true;
  lifelong_pub_.publish(message);
}

void FleetRos::finish(const std::string& why)
{
  done_ = true;
  const bool lifelong = params_.duration_s > 0.0;
  if (!lifelong)
    monitor_->finish(*world_);  // a lifelong run ends with orders under way: they are in its orders_open
  warehouse_model::RunMetrics m;
  m.time_s = world_->deliveries().empty() ? world_->now() : world_->deliveries().back().time;
  m.pallets = static_cast<int>(world_->deliveries().size());
  for (std::size_t v = 0; v < world_->vehicleCount(); ++v)
    m.distance_m += world_->distance(v);
  const double n = static_cast<double>(world_->vehicleCount());
  for (const warehouse_msgs::VehicleState& state : last_states_.vehicles)
  {
    ROS_INFO("warehousim: %s moving_s=%.1f waiting_s=%.1f idle_s=%.1f (scheduler, at t=%.2f s)", state.vehicle.c_str(),
             state.moving_s, state.waiting_s, state.idle_s, last_states_.header.stamp.toSec());
    warehouse_model::addVehicleShares(m, state.idle_s, state.waiting_s, n);
  }
  m.deadlocks = monitor_->deadlocks();
  m.collisions = monitor_->collisions();
  m.order_violations = monitor_->orderViolations();
  m.lost_or_duplicated = monitor_->lostOrDuplicated();
  if (!lifelong)  // bounds on a makespan: a lifelong run has none
  {
    m.lb_s = warehouse_model::timeLowerBound(*graph_, orders_, params_.sim.timing(), world_->vehicleCount());
    m.lb_tight_s =
      warehouse_model::tightTimeLowerBound(*graph_, orders_, params_.sim.timing(), world_->vehicleCount()).value();
  }
  m.loading = warehouse_model::loadingSequences(world_->deliveries(), orders_);
  for (const std::string& line : monitor_->report())
    ROS_ERROR_STREAM("warehousim: " << line);
  for (std::size_t k = 0; k < last_status_.undeliverable_ids.size(); ++k)
    ROS_WARN_STREAM("warehousim: not deliverable: mission "
                    << last_status_.undeliverable_ids[k] << ": "
                    << (k < last_status_.undeliverable_reasons.size() ? last_status_.undeliverable_reasons[k]
                                                                      : std::string("(no reason given)")));
  ROS_INFO_STREAM("warehousim: " << why);
  std::printf("%s\n", warehouse_model::metricsLine(m).c_str());
  for (const auto& [truck, sequence] : m.loading)
    std::printf("%s: %s\n", truck.c_str(), sequence.c_str());
  if (lifelong)
    finishLifelong();
  std::fflush(stdout);

  warehouse_msgs::Metrics metrics = warehouse_model::toMessage(m);
  metrics.header.stamp = ros::Time::now();
  metrics.pallets_ordered = static_cast<std::uint32_t>(orders_.missions.size());
  metrics.pallets_undeliverable = static_cast<std::uint32_t>(last_status_.undeliverable_ids.size());
  metrics.order_violations += static_cast<std::uint32_t>(m.lost_or_duplicated);  // the monitor's too
  metrics.complete = m.pallets + metrics.pallets_undeliverable == static_cast<std::uint32_t>(orders_.missions.size()) &&
                     monitor_->clean();
  metrics_pub_.publish(metrics);
  if (params_.exit_when_done)  // a moment for the latched figures to reach recorders and listeners
    exit_timer_ = nh_.createWallTimer(
      ros::WallDuration(1.0), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
}

}  // namespace warehousim
