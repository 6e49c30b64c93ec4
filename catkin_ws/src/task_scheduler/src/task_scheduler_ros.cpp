#include "task_scheduler/task_scheduler_ros.h"

#include "task_scheduler/resource_well_formed.h"
#include "task_scheduler/route_markers.h"

#include <map_processing/fleet.h>
#include <map_processing/graph_conversion.h>
#include <ros/file_log.h>
#include <warehouse_msgs/PalletEvent.h>
#include <warehouse_msgs/VehicleStateArray.h>
#include <warehouse_params/ros_source.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace task_scheduler
{
namespace
{
std::uint8_t toStateCode(const VehicleReport& report)
{
  if (report.broken)
    return warehouse_msgs::VehicleState::FAULT;
  if (report.activity == Activity::Offline)
    return warehouse_msgs::VehicleState::OFFLINE;
  if (report.phase == VehiclePhase::Picking || report.phase == VehiclePhase::Dropping)
    return warehouse_msgs::VehicleState::LIFTING;
  if (report.activity == Activity::Waiting)
    return warehouse_msgs::VehicleState::WAITING;
  return report.activity == Activity::Idle ? warehouse_msgs::VehicleState::IDLE : warehouse_msgs::VehicleState::MOVING;
}

}  // namespace

SchedulerNodeParams loadSchedulerNodeParams(const ros::NodeHandle& private_nh)
{
  SchedulerNodeParams params;
  // bound_port: what a node that died set (it sets it once it listens), seen by the one started again.
  warehouse_params::readStrictly(private_nh, params, {"bound_port"});
  const SchedulerParams& s = params.scheduler;
  if (!params.journal_file.empty() && params.journal_file.front() != '/')
    params.journal_file = ros::file_log::getLogDirectory() + "/" + params.journal_file;
  std::string invalid = s.validate();
  if (invalid.empty() && params.vehicles < 0)
    invalid = "vehicles: must be >= 0";
  if (invalid.empty() && !(params.poll_rate_hz > 0.0))
    invalid = "poll_rate_hz: must be > 0";
  if (invalid.empty() && !(params.status_period_s > 0.0))
    invalid = "status_period_s: must be > 0";
  if (invalid.empty() &&
      !(params.report_time_tolerance_s > 0.0 && params.report_time_tolerance_s <= ReportClock::kMaxToleranceS))
    invalid = "report_time_tolerance_s: must be in (0, " + std::to_string(ReportClock::kMaxToleranceS) + "]";
  if (invalid.empty() && params.fleet_key_file.empty())
    invalid = "fleet_key_file: required (the GoTo fleet key; `rosrun goto_protocol goto_key new <file>` makes one)";
  if (invalid.empty())
    invalid = goto_protocol::loadKeyParameter("fleet_key_file", params.fleet_key_file, params.fleet_key);
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

TaskSchedulerRos::TaskSchedulerRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadSchedulerNodeParams(private_nh)), nh_(nh), private_nh_(private_nh)
{
  // Set once the server listens: a client of a server on port 0 waits for it, never for a stale one.
  private_nh_.deleteParam("bound_port");
  // Latched: a node that starts late (or restarts) gets the states it must answer at once.
  states_pub_ = nh.advertise<warehouse_msgs::VehicleStateArray>("vehicle_states", 16, true);
  events_pub_ = nh.advertise<warehouse_msgs::PalletEvent>("pallet_events", 64);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("task_scheduler/markers", 4);
  graph_sub_ = nh.subscribe("warehouse_graph", 1, &TaskSchedulerRos::onGraph, this);
  assignments_sub_ = nh.subscribe("assignments", 16, &TaskSchedulerRos::onAssignments, this);
  status_sub_ = nh.subscribe("mission_status", 16, &TaskSchedulerRos::onMissionStatus, this);
  record_srv_ = nh.advertiseService("mission_record", &TaskSchedulerRos::onMissionRecord, this);
}

void TaskSchedulerRos::onGraph(const warehouse_msgs::WarehouseGraph& message)
{
  if (link_)
    return;
  graph_ = std::make_unique<map_processing::LaneGraph>(map_processing::fromMessage(message));
  startRun();  // the scheduler, its GoTo server, the vehicles, and what a journal says of them
  // Where the resources are not well-formed, a vehicle waiting at some endpoint holds others up: say which.
  const ResourceWellFormedness well_formed = wellFormed(scheduler().model());
  if (well_formed.well_formed)
    ROS_INFO_STREAM("task_scheduler: resources " << well_formed.line);
  else
    ROS_WARN_STREAM("task_scheduler: resources " << well_formed.line);
  for (const std::string& detail : well_formed.details)
    ROS_WARN_STREAM("task_scheduler:   " << detail);
  for (const CrampedEndpoint& cramped : scheduler().physical().cramped)
    ROS_WARN_STREAM("task_scheduler: " << cramped.text);
  // Where the vehicles find the port, the OS's choice when ~port is 0 (several systems on one host).
  private_nh_.setParam("bound_port", static_cast<int>(link_->server().port()));
  ROS_INFO_STREAM("task_scheduler: " << scheduler().vehicles().size() << " vehicles, supervisor "
                                     << scheduler().supervisor().safetyTestName() << ", GoTo server on "
                                     << params_.scheduler.address << ":" << link_->server().port());
  poll_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / params_.poll_rate_hz), &TaskSchedulerRos::onPoll, this);
  publishStates();
}

void TaskSchedulerRos::addFleet()
{
  const std::vector<map_processing::NodeId> docks = graph_->stations(map_processing::NodeKind::Dock);
  const std::size_t count = params_.vehicles > 0 ? static_cast<std::size_t>(params_.vehicles) : docks.size();
  if (count > docks.size())
    throw std::invalid_argument("task_scheduler: " + std::to_string(count) + " vehicles but only " +
                                std::to_string(docks.size()) + " docks");
  for (std::size_t v = 0; v < count; ++v)
  {
    scheduler().addVehicle(map_processing::vehicleName(v), docks[v], now());
    scheduler().setOnline(map_processing::vehicleName(v), false, now());  // until its GoTo session starts
  }
}

void TaskSchedulerRos::onAssignments(const warehouse_msgs::AssignmentArray& message)
{
  if (!link_)
    return;
  const InputTime input = journalInput("assign", journalFields(message));
  takeAssignmentsMessage(message);
}

void TaskSchedulerRos::takeAssignmentsMessage(const warehouse_msgs::AssignmentArray& message)
{
  // A planner sends an answer again when our states show it not taken: if it had only crossed them, it is here.
  const auto same = [&](const warehouse_msgs::AssignmentArray& held) { return held.answers == message.answers; };
  if (message.answers != 0 && (message.answers <= sync_.assignmentsRevision() ||
                               std::any_of(held_assignments_.begin(), held_assignments_.end(), same)))
    return;
  // The two halves of the planner's answer come on two topics, in either order; they are taken in
  // in the batch run's order, whatever the transport did: the status (which pallets the trucks
  // take now) before the assignments, then the poke.
  if (message.answers > sync_.statusRevision())
  {
    held_assignments_.push_back(message);
    return;
  }
  const bool poke = takeAssignments(message);
  if (poke)
    scheduler().poke(now());
  publishStates();
}

bool TaskSchedulerRos::takeAssignments(const warehouse_msgs::AssignmentArray& message)
{
  for (const warehouse_msgs::Assignment& a : message.assignments)
  {
    MissionOrder order;
    order.id = static_cast<int>(a.mission.id);
    order.input = graph_->findStation(a.mission.input_station);
    order.output = graph_->findStation(a.mission.output_station);
    if (order.input == map_processing::kNoNode || order.output == map_processing::kNoNode)
    {
      ROS_ERROR_STREAM("task_scheduler: assignment of mission " << order.id << " names unknown stations "
                                                                << a.mission.input_station << " / "
                                                                << a.mission.output_station);
      publishEvent(warehouse_msgs::PalletEvent::RETURNED, a.vehicle, order.id, "unknown station");
      continue;
    }
    // A mission held or delivered already is never taken twice: the answer of a planner that died, still in
    // flight when its successor (which recovered the missions held) answered the same states.
    const std::string holder = scheduler().holderOf(order.id);
    if (!holder.empty() || delivered_.count(order.id) > 0)
    {
      ROS_ERROR_STREAM("task_scheduler: mission " << order.id << " is "
                                                  << (holder.empty() ? "delivered" : "held by " + holder)
                                                  << " already: its assignment to " << a.vehicle << " is dropped");
      continue;
    }
    // The mission's status may come after its assignment: the assignment says whether it may be delivered.
    if (a.deliverable)
      deliverable_.insert(order.id);
    try
    {
      scheduler().assign(a.vehicle, order, now());
    }
    catch (const std::exception& e)  // unknown vehicle or one already busy: give the mission back
    {
      ROS_WARN_STREAM("task_scheduler: " << e.what());
      publishEvent(warehouse_msgs::PalletEvent::RETURNED, a.vehicle, order.id, e.what());
    }
  }
  if (!message.assignments.empty())
    sync_.changed();
  return sync_.assignmentsAnswered(message.answers);
}

void TaskSchedulerRos::onMissionStatus(const warehouse_msgs::MissionStatus& message)
{
  if (!link_)  // the journal's first record keeps what this says
  {
    deliverable_.clear();
    deliverable_.insert(message.deliverable.begin(), message.deliverable.end());
    return;
  }
  const InputTime input = journalInput("status", journalFields(message));
  takeStatus(message);
}

void TaskSchedulerRos::takeStatus(const warehouse_msgs::MissionStatus& message)
{
  deliverable_.clear();
  deliverable_.insert(message.deliverable.begin(), message.deliverable.end());
  // The planner has had its say on the last deliveries: vehicles it gave nothing may head home,
  // and pallets now allowed may go to their trucks.
  bool poke = sync_.statusAnswered(message.answers);
  while (!held_assignments_.empty() && held_assignments_.front().answers <= sync_.statusRevision())
  {
    poke = takeAssignments(held_assignments_.front()) || poke;
    held_assignments_.pop_front();
  }
  if (poke)
    scheduler().poke(now());
  publishStates();
}

bool TaskSchedulerRos::onMissionRecord(warehouse_msgs::GetMissionRecord::Request& request,
                                       warehouse_msgs::GetMissionRecord::Response& response)
{
  // seq k is events_[k - 1].
  const std::size_t after = static_cast<std::size_t>(std::min<std::uint64_t>(request.after, events_.size()));
  response.events.assign(events_.begin() + static_cast<std::ptrdiff_t>(after), events_.end());
  response.pallet_events = sync_.events();
  if (!link_)
    return true;
  for (const auto& [vehicle, order] : scheduler().heldMissions())
  {
    warehouse_msgs::Assignment held;
    held.vehicle = vehicle;
    held.mission.id = static_cast<std::uint32_t>(order.id);
    held.mission.input_station = graph_->node(order.input).name;
    held.mission.output_station = graph_->node(order.output).name;
    held.deliverable = deliverable_.count(order.id) > 0;
    response.held.push_back(held);
  }
  return true;
}

void TaskSchedulerRos::onPoll(const ros::WallTimerEvent&)
{
  // The network's heartbeats and timeouts run on a steady clock, not ROS time.
  if (link_->poll(ros::SteadyTime::now().toSec()))
    states_due_ = true;
  // Never states ahead of the commands they follow: a lock-stepped simulator counts on it.
  if (link_->server().outputPending())
    return;
  // Wall time for the steady re-send: under a paused simulated clock the states must still go out.
  if (states_due_ || (ros::WallTime::now() - last_states_).toSec() >= params_.status_period_s)
    sendStates();
}

void TaskSchedulerRos::sendStates()
{
  states_due_ = false;
  last_states_ = ros::WallTime::now();
  warehouse_msgs::VehicleStateArray states;
  states.header.stamp.fromSec(now());
  states.revision = sync_.revision();
  states.pallet_events = sync_.events();
  states.answered = sync_.answered();
  for (const VehicleReport& report : scheduler().reports(now()))
  {
    warehouse_msgs::VehicleState state;
    state.header.stamp = states.header.stamp;
    state.vehicle = report.id;
    state.state = toStateCode(report);
    state.last_node = report.last_node;
    if (report.last_node != map_processing::kNoNode)
    {
      state.pose.x = graph_->node(report.last_node).position.x;
      state.pose.y = graph_->node(report.last_node).position.y;
    }
    state.mission_id = report.mission;
    state.next_mission_id = report.next_mission;
    state.loaded = report.loaded;
    state.distance_m = report.distance_m;
    state.moving_s = report.metrics.moving_s;
    state.waiting_s = report.metrics.waiting_s;
    state.idle_s = report.metrics.idle_s;
    state.route_arcs.assign(report.route_arcs.begin(), report.route_arcs.end());
    state.granted_arcs.assign(report.granted_arcs.begin(), report.granted_arcs.end());
    state.fault = report.fault;
    state.blocked_nodes.assign(report.blocked_nodes.begin(), report.blocked_nodes.end());
    state.blocked_arcs.assign(report.blocked_arcs.begin(), report.blocked_arcs.end());
    state.reports = link_->reports(report.id);
    state.commands = link_->server().commandsSent(report.id);
    states.vehicles.push_back(state);
  }
  states_pub_.publish(states);
  if (markers_pub_.getNumSubscribers() > 0)
    markers_pub_.publish(routeMarkers(*graph_, states));
}

void TaskSchedulerRos::publishEvent(std::uint8_t kind, const std::string& vehicle, int mission,
                                    const std::string& reason)
{
  warehouse_msgs::PalletEvent event;
  event.header.stamp.fromSec(now());
  event.seq = sync_.eventPublished();
  event.kind = kind;
  event.vehicle = vehicle;
  event.mission_id = mission;
  event.reason = reason;
  events_.push_back(event);
  if (kind == warehouse_msgs::PalletEvent::DELIVERED)
    delivered_.insert(mission);
  if (deferring_)
    deferred_events_.push_back(event);
  else if (!replay_)  // the process that died published it
    events_pub_.publish(event);
}

void TaskSchedulerRos::onPicked(const std::string& vehicle, int mission, double)
{
  publishEvent(warehouse_msgs::PalletEvent::PICKED, vehicle, mission, "");
}

void TaskSchedulerRos::onDelivered(const std::string& vehicle, int mission, double)
{
  deliverable_.erase(mission);
  publishEvent(warehouse_msgs::PalletEvent::DELIVERED, vehicle, mission, "");
  sync_.deliveryPublished();
}

void TaskSchedulerRos::onMissionFailed(const std::string& vehicle, int mission, const std::string& reason, double)
{
  ROS_WARN_STREAM("task_scheduler: mission " << mission << " of " << vehicle
                                             << " goes back to the planner: " << reason);
  publishEvent(warehouse_msgs::PalletEvent::RETURNED, vehicle, mission, reason);
}

void TaskSchedulerRos::onStranded(const std::string& vehicle, int mission, const std::string& reason, double)
{
  ROS_WARN_STREAM("task_scheduler: the pallet of mission " << mission << " is stranded: " << reason);
  publishEvent(warehouse_msgs::PalletEvent::STRANDED, vehicle, mission, reason);
}

void TaskSchedulerRos::log(Level level, const std::string& text)
{
  if (level == Level::Error)
    ROS_ERROR_STREAM("task_scheduler: " << text);
  else if (level == Level::Warning)
    ROS_WARN_STREAM("task_scheduler: " << text);
  else
    ROS_INFO_STREAM("task_scheduler: " << text);
}

}  // namespace task_scheduler
