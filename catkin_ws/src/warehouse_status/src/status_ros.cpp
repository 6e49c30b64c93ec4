#include "warehouse_status/status_ros.h"

#include <map_processing/graph_conversion.h>
#include <mission_planner/mission_conversion.h>
#include <mission_planner/truck_order.h>
#include <visualization_msgs/MarkerArray.h>
#include <warehouse_model/lifelong_metrics.h>
#include <warehouse_model/metrics_conversion.h>
#include <warehouse_params/ros_source.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "warehouse_status/status_markers.h"
#include "warehouse_status/status_report.h"

namespace warehouse_status
{

StatusNodeParams loadStatusNodeParams(const ros::NodeHandle& private_nh)
{
  StatusNodeParams params;
  warehouse_params::readStrictly(private_nh, params, {});
  const StatusParams& s = params.status;
  std::string invalid = s.validate();
  if (invalid.empty() && params.report_name.empty())
    invalid = "report_name: must not be empty";
  if (invalid.empty())
    invalid = warehouse_model::settleLifelongWindow(params.duration_s, params.warmup_s);
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

warehouse_msgs::Metrics toMessage(const LiveMetrics& live, const ros::Time& stamp)
{
  warehouse_msgs::Metrics message = warehouse_model::toMessage(live.run);
  message.header.stamp = stamp;
  message.pallets_ordered = static_cast<std::uint32_t>(live.pallets_ordered);
  message.complete = live.complete;
  return message;
}

warehouse_msgs::WarehouseStatus toMessage(const WarehouseState& state, const ros::Time& stamp)
{
  warehouse_msgs::WarehouseStatus message;
  message.header.stamp = stamp;
  message.header.frame_id = "map";
  message.map_name = state.mapName();
  for (const auto& [name, vehicle] : state.vehicles())
  {
    const VehicleReport& r = vehicle.last;
    warehouse_msgs::VehicleStatus v;
    v.vehicle = name;
    v.state = static_cast<std::uint8_t>(r.mode);
    v.pose.x = r.x;
    v.pose.y = r.y;
    v.pose.theta = r.theta;
    v.last_node = r.last_node;
    v.mission_id = r.mission_id;
    v.loaded = r.loaded;
    v.pallet_id = vehicle.pallet;
    const auto mission = state.missions().find(vehicle.pallet >= 0 ? vehicle.pallet : r.mission_id);
    if (mission != state.missions().end())
      v.pallet_type = mission->second.pallet_type;
    v.route_arcs = r.route_arcs;
    v.granted_arcs = r.granted_arcs;
    v.distance_m = vehicle.distance_m;
    v.moving_s = r.moving_s;
    v.waiting_s = r.waiting_s;
    v.idle_s = r.idle_s;
    v.last_update.fromSec(std::max(0.0, vehicle.stamp));
    message.vehicles.push_back(v);
  }
  std::map<std::string, std::uint32_t> pending_at, ordered;
  for (const auto& [id, mission] : state.missions())
  {
    ++ordered[mission.truck];
    if (state.phase(id) == MissionPhase::Pending)
      for (const auto& [name, station] : state.stations())
        if (station.pallet_type == mission.pallet_type)
        {
          ++pending_at[name];
          break;
        }
  }
  for (const auto& [name, station] : state.stations())
  {
    warehouse_msgs::StationStatus s;
    s.name = name;
    s.pallet_type = station.pallet_type;
    s.node = station.node;
    s.stock = static_cast<std::uint32_t>(station.stock());
    s.picked = static_cast<std::uint32_t>(station.picked);
    s.pending = pending_at[name];
    message.stations.push_back(s);
  }
  const std::map<std::string, std::string> sequences = state.loadingSequences();
  const std::map<std::string, int> violations = state.orderViolations();
  for (const auto& [name, truck] : state.trucks())
  {
    warehouse_msgs::TruckStatus t;
    t.name = name;
    t.node = truck.node;
    t.ordered = ordered[name];
    t.loaded = static_cast<std::uint32_t>(truck.loaded.size());
    for (const LoadedPallet& pallet : truck.loaded)
    {
      t.pallet_ids.push_back(pallet.mission);
      t.pallet_types.push_back(pallet.pallet_type);
      t.stops.push_back(static_cast<std::uint32_t>(pallet.stop));
      t.times.push_back(pallet.time);
    }
    const auto sequence = sequences.find(name);
    if (sequence != sequences.end())
      t.loading = sequence->second;
    const auto violation = violations.find(name);
    if (violation != violations.end())
      t.order_violations = static_cast<std::uint32_t>(violation->second);
    const std::vector<VisitProgress> progress = state.visitProgress(truck);
    for (std::size_t k = 0; k < truck.visits.size(); ++k)
    {
      warehouse_msgs::TruckVisit v;
      v.source = truck.visits[k].source;
      v.announced_s = truck.visits[k].announced_s;
      v.pallets = static_cast<std::uint32_t>(truck.visits[k].missions.size());
      v.state = static_cast<std::uint8_t>(progress[k].state);
      v.left_s = progress[k].left_s;
      v.loaded = static_cast<std::uint32_t>(progress[k].loaded);
      v.undeliverable = static_cast<std::uint32_t>(progress[k].undeliverable);
      t.visits.push_back(v);
    }
    message.trucks.push_back(t);
  }
  const MissionProgress& progress = state.missionProgress();
  message.missions_pending = progress.pending;
  message.missions_active = progress.active;
  message.missions_done = progress.done;
  message.missions_undeliverable = progress.undeliverable;
  for (const auto& [id, mission] : state.missions())
    switch (state.phase(id))
    {
      case MissionPhase::Pending:
        message.pending_ids.push_back(id);
        break;
      case MissionPhase::Active:
        message.active_ids.push_back(id);
        break;
      case MissionPhase::Done:
        message.done_ids.push_back(id);
        break;
      case MissionPhase::Undeliverable:
        message.undeliverable_ids.push_back(id);
        break;
    }
  message.metrics = toMessage(state.metrics(), stamp);
  message.rejected_events = static_cast<std::uint32_t>(state.rejected());
  return message;
}

StatusRos::StatusRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadStatusNodeParams(private_nh)),
    state_(params_.status.production_delay_s, params_.status.deadlock_timeout_s),
    nh_(nh)
{
  state_.setLifelong(params_.duration_s, params_.warmup_s);
  status_pub_ = nh.advertise<warehouse_msgs::WarehouseStatus>("warehouse_status", 1, true);
  // Not "metrics": warehousim's fleet node publishes the run's final figures there.
  metrics_pub_ = nh.advertise<warehouse_msgs::Metrics>("status_metrics", 1, true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("warehouse_status/markers", 1, true);
  if (!params_.scenario_dir.empty())
  {
    // Known from the start: a mission whose assignment we miss (joined late) still counts.
    const std::vector<mission_planner::TruckOrder> orders = mission_planner::readScenario(params_.scenario_dir);
    std::map<std::string, std::string> sources;  // each truck's first visit is named after its order file
    for (const mission_planner::TruckOrder& order : orders)
      sources[order.truck] = std::filesystem::path(order.file).filename().string();
    const mission_planner::MissionPlan plan = mission_planner::makeMissions(orders);
    warnIf(state_.applyPlan(plan.missions, sources));
    warehouse_msgs::MissionList list;
    list.header.stamp = ros::Time::now();
    for (const mission_planner::Mission& m : plan.missions)
    {
      list.missions.push_back(mission_planner::toMessage(m));
    }
    missions_pub_ = nh.advertise<warehouse_msgs::MissionList>("warehouse_status/missions", 1, true);
    missions_pub_.publish(list);
  }
  else
    missions_sub_ = nh.subscribe("warehouse_status/missions", 1, &StatusRos::onMissions, this);
  graph_sub_ = nh.subscribe("warehouse_graph", 1, &StatusRos::onGraph, this);
  assignments_sub_ = nh.subscribe("assignments", 64, &StatusRos::onAssignments, this);
  status_sub_ = nh.subscribe("mission_status", 64, &StatusRos::onMissionStatus, this);
  states_sub_ = nh.subscribe("vehicle_states", 256, &StatusRos::onVehicleStates, this);
  events_sub_ = nh.subscribe("pallet_events", 256, &StatusRos::onPalletEvent, this);
  collisions_sub_ = nh.subscribe("collisions", 64, &StatusRos::onCollision, this);
  accepted_sub_ = nh.subscribe("accepted_orders", 1, &StatusRos::onAcceptedOrders, this);
  if (state_.lifelong())
    lifelong_pub_ = nh.advertise<warehouse_msgs::LifelongMetrics>("status_lifelong", 1, true);
  publish_timer_ = nh.createWallTimer(ros::WallDuration(params_.status.publish_period_s), &StatusRos::onPublish, this);
  if (params_.headless)
    progress_timer_ =
      nh.createWallTimer(ros::WallDuration(params_.status.progress_period_s), &StatusRos::onProgress, this);
}

StatusRos::~StatusRos()
{
  // roslaunch may stop us right after the last delivery: the report must not be lost.
  if (state_.runOver())
    report();
}

void StatusRos::warnIf(const std::string& warning)
{
  if (!warning.empty())
    ROS_WARN_STREAM("warehouse_status: " << warning);
}

void StatusRos::onGraph(const warehouse_msgs::WarehouseGraph& message)
{
  try
  {
    // The map's name, not the path it was read from.
    warnIf(state_.applyGraph(map_processing::fromMessage(message), std::filesystem::path(message.map_name).stem()));
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM("warehouse_status: warehouse_graph ignored: " << e.what());
  }
}

void StatusRos::onMissions(const warehouse_msgs::MissionList& message)
{
  std::vector<mission_planner::Mission> missions;
  for (const warehouse_msgs::Mission& m : message.missions)
    missions.push_back(mission_planner::fromMessage(m));
  warnIf(state_.applyPlan(missions));
}

void StatusRos::onAssignments(const warehouse_msgs::AssignmentArray& message)
{
  for (const warehouse_msgs::Assignment& a : message.assignments)
    warnIf(state_.applyAssignment({a.vehicle, mission_planner::fromMessage(a.mission)}, message.header.stamp.toSec()));
}

void StatusRos::onMissionStatus(const warehouse_msgs::MissionStatus& message)
{
  MissionProgress progress;
  progress.pending = message.pending;
  progress.assignable = message.assignable;
  progress.active = message.active;
  progress.done = message.done;
  progress.undeliverable = message.undeliverable;
  for (const warehouse_msgs::Mission& m : message.missions_pending)
    progress.missions_pending.push_back(mission_planner::fromMessage(m));
  warnIf(state_.applyMissionStatus(progress, message.header.stamp.toSec()));
}

void StatusRos::onVehicleStates(const warehouse_msgs::VehicleStateArray& message)
{
  for (const warehouse_msgs::VehicleState& s : message.vehicles)
  {
    VehicleReport r;
    r.vehicle = s.vehicle;
    r.mode = s.state <= static_cast<std::uint8_t>(VehicleMode::Offline) ? static_cast<VehicleMode>(s.state)
                                                                        : VehicleMode::Fault;
    r.x = s.pose.x;
    r.y = s.pose.y;
    r.theta = s.pose.theta;
    r.last_node = s.last_node;
    r.mission_id = s.mission_id;
    r.loaded = s.loaded;
    r.route_arcs = s.route_arcs;
    r.granted_arcs = s.granted_arcs;
    r.distance_m = s.distance_m;
    r.moving_s = s.moving_s;
    r.waiting_s = s.waiting_s;
    r.idle_s = s.idle_s;
    const double stamp = (s.header.stamp.isZero() ? message.header.stamp : s.header.stamp).toSec();
    warnIf(state_.applyVehicleState(r, stamp));
  }
}

void StatusRos::onPalletEvent(const warehouse_msgs::PalletEvent& message)
{
  if (message.kind > static_cast<std::uint8_t>(PalletKind::Stranded))
  {
    ROS_WARN_STREAM("warehouse_status: pallet_events: unknown kind " << static_cast<int>(message.kind) << ", ignored");
    return;
  }
  PalletReport e;
  e.kind = static_cast<PalletKind>(message.kind);
  e.mission_id = message.mission_id;
  e.pallet_type = message.pallet_type;
  e.station = message.station;
  e.vehicle = message.vehicle;
  e.truck = message.truck;
  e.reason = message.reason;
  warnIf(state_.applyPalletEvent(e, message.header.stamp.toSec()));
}

void StatusRos::onCollision(const warehouse_msgs::CollisionEvent& message)
{
  warnIf(state_.applyCollision({message.a, message.b, message.position.x, message.position.y},
                               message.header.stamp.toSec()));
}

void StatusRos::onAcceptedOrders(const warehouse_msgs::AcceptedOrders& message)
{
  // The list grows; a planner started again publishes it whole again: the ones not yet seen are the new ones.
  for (; accepted_orders_ < message.orders.size(); ++accepted_orders_)
  {
    const std::size_t k = accepted_orders_;
    const warehouse_msgs::TruckOrder& order = message.orders[k];
    TruckVisitView visit;
    visit.source = order.source;
    visit.announced_s = k < message.accepted_s.size() ? message.accepted_s[k] : message.header.stamp.toSec();
    const std::uint32_t count = k < message.missions.size() ? message.missions[k] : 0;
    const std::uint32_t first = k < message.first_mission.size() ? message.first_mission[k] : 0;
    for (std::uint32_t m = 0; m < count; ++m)
      visit.missions.push_back(static_cast<long>(first) + m);
    std::string truck;
    try
    {
      truck = mission_planner::parseTruckOrder(order.xml, order.source, std::numeric_limits<int>::max()).truck;
    }
    catch (const std::exception& e)  // the planner accepted it: a planner that parses otherwise
    {
      warnIf(std::string("accepted_orders: an order the planner accepted does not parse here, ignored: ") + e.what());
      continue;
    }
    warnIf(state_.applyOrder(truck, visit));
  }
}

void StatusRos::onPublish(const ros::WallTimerEvent&)
{
  const ros::Time stamp = ros::Time::now();
  state_.applyClock(stamp.toSec());
  status_pub_.publish(toMessage(state_, stamp));
  metrics_pub_.publish(toMessage(state_.metrics(), stamp));
  markers_pub_.publish(statusMarkers(state_, stamp));
  const std::optional<warehouse_model::LifelongMetrics> lifelong = state_.lifelongMetrics();
  if (lifelong)
  {
    warehouse_msgs::LifelongMetrics figures = warehouse_model::toMessage(*lifelong);
    figures.header.stamp = stamp;
    figures.final = state_.runOver();
    lifelong_pub_.publish(figures);
  }
  if (!state_.runOver())
    return;
  report();
  if (params_.exit_when_done && !exit_timer_.isValid())  // a moment for the last figures to reach listeners
    exit_timer_ = nh_.createWallTimer(
      ros::WallDuration(1.0), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
}

void StatusRos::onProgress(const ros::WallTimerEvent& event)
{
  const double wall = event.current_real.toSec();
  const double wall_elapsed = progress_wall_ < 0.0 ? 0.0 : wall - progress_wall_;
  ROS_INFO_STREAM("warehouse_status: " << progressLine(state_, state_.now() - progress_sim_, wall_elapsed));
  progress_wall_ = wall;
  progress_sim_ = state_.now();
}

void StatusRos::report()
{
  // Written again only if a late event changed the figures.
  const LiveMetrics live = state_.metrics();
  const std::string row = warehouse_model::metricsLine(live.run);
  if (row == reported_)
    return;
  reported_ = row;
  std::printf("warehouse_status: %s\n", row.c_str());
  if (const std::optional<warehouse_model::LifelongMetrics> lifelong = state_.lifelongMetrics())
    std::printf("warehouse_status: %s\n", warehouse_model::lifelongLine(*lifelong).c_str());
  for (const auto& [truck, sequence] : live.run.loading)
    std::printf("warehouse_status: %s: %s\n", truck.c_str(), sequence.c_str());
  std::fflush(stdout);
  if (params_.status.report_dir.empty())
    return;
  const std::string error = writeReport(state_, params_.status.report_dir, params_.report_name);
  if (!error.empty())
    ROS_ERROR_STREAM("warehouse_status: report not written: " << error);
  else
    ROS_INFO_STREAM("warehouse_status: report in " << params_.status.report_dir << "/" << params_.report_name
                                                   << ".{yaml,md}");
}

}  // namespace warehouse_status
