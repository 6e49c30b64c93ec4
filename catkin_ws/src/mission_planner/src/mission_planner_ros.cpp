#include "mission_planner/mission_planner_ros.h"

#include <map_processing/graph_conversion.h>
#include <warehouse_msgs/AssignmentArray.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_params/ros_source.h>

#include <ros/file_log.h>

#include <algorithm>
#include <stdexcept>

#include "mission_planner/mission_conversion.h"

namespace mission_planner
{
PlannerNodeParams loadPlannerNodeParams(const ros::NodeHandle& private_nh)
{
  PlannerNodeParams params;
  warehouse_params::readStrictly(private_nh, params, {});
  if (params.scenario_dir.empty())
    throw std::invalid_argument(private_nh.resolveName("scenario_dir") + ": required parameter missing");
  const PlannerParams& p = params.planner;
  std::string invalid = p.validateForNode();
  if (invalid.empty() && !(params.fleet_wait_s >= 0.0))
    invalid = "fleet_wait_s: must be >= 0";
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  if (!params.accepted_orders_file.empty() && params.accepted_orders_file.front() != '/')
    params.accepted_orders_file = ros::file_log::getLogDirectory() + "/" + params.accepted_orders_file;
  return params;
}

VehicleStatus fromMessage(const warehouse_msgs::VehicleState& state)
{
  VehicleStatus status;
  status.name = state.vehicle;
  status.from = state.last_node;
  const bool working =
    state.state != warehouse_msgs::VehicleState::FAULT && state.state != warehouse_msgs::VehicleState::OFFLINE;
  status.idle = state.mission_id < 0 && working;
  status.takes_next = state.mission_id >= 0 && state.next_mission_id < 0 && working;
  status.driven_m = state.distance_m;
  status.moving_s = state.moving_s;
  return status;
}

MissionPlannerRos::MissionPlannerRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadPlannerNodeParams(private_nh)),
    nh_(nh),
    orders_(readScenario(params_.scenario_dir, params_.planner.max_pallets_per_order))
{
  makeStrategy(params_.planner);  // an unknown method fails now, not when the graph arrives
  assignments_pub_ = nh.advertise<warehouse_msgs::AssignmentArray>("assignments", 16);
  status_pub_ = nh.advertise<warehouse_msgs::MissionStatus>("mission_status", 1, true);
  graph_sub_ = nh.subscribe("warehouse_graph", 1, &MissionPlannerRos::onGraph, this);
  vehicles_sub_ = nh.subscribe("vehicle_states", 16, &MissionPlannerRos::onVehicles, this);
  events_sub_ = nh.subscribe("pallet_events", 64, &MissionPlannerRos::onPalletEvent, this);
  if (!params_.accepted_orders_file.empty())
  {
    std::string warning;
    kept_ = readAcceptedOrders(params_.accepted_orders_file, &warning);
    if (!warning.empty())
      ROS_WARN_STREAM("mission_planner: " << warning);
  }
  accepted_pub_ = nh.advertise<warehouse_msgs::AcceptedOrders>("accepted_orders", 1, true);
  results_pub_ = nh.advertise<warehouse_msgs::OrderResult>("order_results", 16);
  orders_sub_ = nh.subscribe("orders", 16, &MissionPlannerRos::onOrder, this);
  submit_srv_ = nh.advertiseService("submit_order", &MissionPlannerRos::onSubmitOrder, this);
  service_srv_ = nh.advertiseService("set_vehicle_service", &MissionPlannerRos::onSetVehicleService, this);
  out_of_service_pub_ = nh.advertise<warehouse_msgs::VehicleNames>("vehicles_out_of_service", 1, true);
  out_of_service_pub_.publish(warehouse_msgs::VehicleNames());
}

void MissionPlannerRos::noteAccepted(const SubmittedOrder& accepted, const std::vector<MissionId>& ids)
{
  warehouse_msgs::TruckOrder order;
  order.source = accepted.source;
  order.xml = accepted.xml;
  accepted_.orders.push_back(order);
  accepted_.accepted_s.push_back(accepted.accepted_s);
  accepted_.first_mission.push_back(static_cast<std::uint32_t>(ids.empty() ? 0 : ids.front()));
  accepted_.missions.push_back(static_cast<std::uint32_t>(ids.size()));
}

void MissionPlannerRos::takeKeptOrders()
{
  for (const SubmittedOrder& kept : kept_)
  {
    // Accepted once on this map: refused now, the missions after it would be numbered otherwise than the
    // scheduler's record has them. Fatal, naming the file.
    std::vector<MissionId> ids;
    try
    {
      ids = planner_->submitOrder(kept.xml, kept.source);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(params_.accepted_orders_file + ": an order kept there is refused now: " + e.what());
    }
    noteAccepted(kept, ids);
  }
  if (!kept_.empty())
    ROS_WARN_STREAM("mission_planner: planned again the " << kept_.size() << " orders accepted while running before ("
                                                          << params_.accepted_orders_file << ")");
  kept_.clear();
  accepted_.header.stamp = ros::Time::now();
  accepted_pub_.publish(accepted_);
}

warehouse_msgs::OrderResult MissionPlannerRos::submit(const warehouse_msgs::TruckOrder& order)
{
  warehouse_msgs::OrderResult result;
  result.source = order.source.empty() ? std::string("submitted order") : order.source;
  if (!planner_)
  {
    result.reason = result.source + ": refused: the planner has no lane graph yet (try again once it has)";
    return result;
  }
  try
  {
    const TruckOrder checked = planner_->checkOrder(order.xml, result.source);
    // Kept before it counts: a planner started again after this plans it too.
    const SubmittedOrder accepted{result.source, order.xml, ros::Time::now().toSec()};
    if (!params_.accepted_orders_file.empty())
      appendAcceptedOrder(params_.accepted_orders_file, accepted);
    const std::vector<MissionId> ids = planner_->addOrder(checked);
    result.mission_ids.assign(ids.begin(), ids.end());
    noteAccepted(accepted, ids);
  }
  catch (const std::exception& e)  // OrderError names source and line; a file that cannot be written, itself
  {
    result.reason = e.what();
    ROS_WARN_STREAM("mission_planner: truck order refused: " << result.reason);
    return result;
  }
  result.accepted = true;
  accepted_.header.stamp = ros::Time::now();
  accepted_pub_.publish(accepted_);
  const Mission& first = planner_->book().plan().missions.at(result.mission_ids.front());
  ROS_INFO_STREAM("mission_planner: truck order " << result.source << " accepted: " << result.mission_ids.size()
                                                  << " missions from " << first.id << ", "
                                                  << loadingGroupsLine(planner_->book().plan(), first.truck));
  dispatchNow();
  return result;
}

bool MissionPlannerRos::onSubmitOrder(warehouse_msgs::SubmitOrder::Request& request,
                                      warehouse_msgs::SubmitOrder::Response& response)
{
  const warehouse_msgs::OrderResult result = submit(request.order);
  response.accepted = result.accepted;
  response.reason = result.reason;
  response.mission_ids = result.mission_ids;
  return true;
}

void MissionPlannerRos::dispatchNow()
{
  // Planned with the live fleet now, outside an answer to the vehicle states: idle vehicles get missions at once (an
  // unnumbered answer, which the scheduler takes as it comes), and everyone sees the change in the status.
  const std::vector<Dispatch> dispatched = fleet_complete_ ? planner_->dispatch() : std::vector<Dispatch>{};
  if (!dispatched.empty())
    publishAssignments(dispatched, 0);
  publishStatus();
}

bool MissionPlannerRos::onSetVehicleService(warehouse_msgs::SetVehicleService::Request& request,
                                            warehouse_msgs::SetVehicleService::Response& response)
{
  response.reason = planner_ ? planner_->setInService(request.vehicle, request.in_service)
                             : "the planner has no lane graph yet, so no fleet";
  response.ok = response.reason.empty();
  if (!response.ok)
    return true;
  ROS_INFO_STREAM("mission_planner: " << request.vehicle << (request.in_service ? " back in" : " out of")
                                      << " service");
  warehouse_msgs::VehicleNames names;
  names.header.stamp = ros::Time::now();
  names.vehicles.assign(planner_->outOfService().begin(), planner_->outOfService().end());
  out_of_service_pub_.publish(names);
  dispatchNow();  // back in service, an idle vehicle gets its work at once
  return true;
}

void MissionPlannerRos::onOrder(const ros::MessageEvent<const warehouse_msgs::TruckOrder>& event)
{
  // A latched order comes again to every planner that subscribes, one started again after taking it included:
  // it would be loaded twice.
  const auto latching = event.getConnectionHeader().find("latching");
  if (latching != event.getConnectionHeader().end() && latching->second == "1")
  {
    warehouse_msgs::OrderResult result;
    result.source = event.getMessage()->source;
    result.reason = result.source +
                    ": refused: sent latched, it would come again to a planner started again and be "
                    "loaded twice (publish it unlatched, or call submit_order)";
    ROS_WARN_STREAM("mission_planner: truck order refused: " << result.reason);
    results_pub_.publish(result);
    return;
  }
  results_pub_.publish(submit(*event.getMessage()));
}

void MissionPlannerRos::onGraph(const warehouse_msgs::WarehouseGraph& message)
{
  if (planner_)
  {
    ROS_WARN("mission_planner: a second graph arrived; keeping the first (missions are under way)");
    return;
  }
  graph_ = std::make_unique<map_processing::LaneGraph>(map_processing::fromMessage(message));
  validateAgainstMap(orders_, *graph_);
  planner_ = std::make_unique<MissionPlanner>(*graph_, makeMissions(orders_), params_.planner);
  takeKeptOrders();
  ROS_INFO_STREAM("mission_planner: " << planner_->book().plan().missions.size() << " missions, method "
                                      << planner_->strategy().name() << ", release " << params_.planner.release);
  // A planner that restarts mid-run takes the scheduler's record first, and its first status is an answer: an
  // unnumbered one would let the scheduler act before this planner had its say (see PlannerSync).
  const std::optional<warehouse_msgs::GetMissionRecord::Response> record = takeRecord();
  if (record && (record->pallet_events > 0 || !record->held.empty()))
  {
    fleet_complete_ = true;  // mid-run: the fleet is what it is
    ROS_WARN_STREAM("mission_planner: started mid-run: took " << record->pallet_events << " pallet events and "
                                                              << record->held.size()
                                                              << " missions held from the task scheduler's record");
  }
  else
    publishStatus();
  answerPending();  // states that came before the graph still want their answer
}

bool MissionPlannerRos::waitingForFleet(const warehouse_msgs::VehicleStateArray& message)
{
  if (fleet_complete_)
    return false;
  if (!first_states_)
    first_states_ = std::make_pair(ros::Time::now(), ros::WallTime::now());
  fleet_complete_ = std::none_of(message.vehicles.begin(), message.vehicles.end(),
                                 [](const warehouse_msgs::VehicleState& state)
                                 { return state.state == warehouse_msgs::VehicleState::OFFLINE; });
  if (!fleet_complete_ && (ros::Time::now() - first_states_->first).toSec() >= params_.fleet_wait_s &&
      (ros::WallTime::now() - first_states_->second).toSec() >= params_.fleet_wait_s)
  {
    ROS_WARN_STREAM("mission_planner: after " << params_.fleet_wait_s << " s part of the fleet is still offline; "
                                              << "dispatching to the vehicles online");
    fleet_complete_ = true;
  }
  return !fleet_complete_;
}

void MissionPlannerRos::onVehicles(const warehouse_msgs::VehicleStateArray& message)
{
  if (!planner_ && message.revision == 0)
    return;
  if (message.revision == 0)  // a scheduler that does not number its states: plan on every one
  {
    updateVehicles(message);
    if (!waitingForFleet(message))
      replan();
    return;
  }
  // Older revisions predate our last answer (and the missions it gave): they would mislead.
  if (message.revision <= answered_)
  {
    resendLostAnswer(message);
    return;
  }
  pending_ = message;
  answerPending();
}

void MissionPlannerRos::resendLostAnswer(const warehouse_msgs::VehicleStateArray& message)
{
  // The scheduler re-sends its states steadily: one that still shows our last answer not taken means it was lost
  // (published before the scheduler's subscription reached a planner that had just started). The very messages go
  // again; one that only crossed the states on the way (it happens about once a run) is ignored by the scheduler as
  // answered already, hence INFO.
  if (message.revision != answered_ || message.answered >= answered_ || !last_answer_)
    return;
  ROS_INFO_STREAM("mission_planner: the task scheduler has not taken our answer to states " << answered_
                                                                                            << ": sending it again");
  assignments_pub_.publish(last_answer_->first);
  status_pub_.publish(last_answer_->second);
}

void MissionPlannerRos::updateVehicles(const warehouse_msgs::VehicleStateArray& states)
{
  // Broken-down vehicles leave the plan, and what they block is planned round.
  std::vector<map_processing::NodeId> nodes;
  std::vector<map_processing::ArcId> arcs;
  for (const warehouse_msgs::VehicleState& state : states.vehicles)
  {
    if (state.state != warehouse_msgs::VehicleState::FAULT)
    {
      planner_->updateVehicle(fromMessage(state));
      continue;
    }
    planner_->removeVehicle(state.vehicle);
    nodes.insert(nodes.end(), state.blocked_nodes.begin(), state.blocked_nodes.end());
    arcs.insert(arcs.end(), state.blocked_arcs.begin(), state.blocked_arcs.end());
  }
  planner_->setBlocked(nodes, arcs);
  reconcile(states);
}

void MissionPlannerRos::reconcile(const warehouse_msgs::VehicleStateArray& states)
{
  // Unnumbered states, states behind the events taken in, or before the scheduler took our last answer, would
  // show missions on their way as lost.
  if (states.revision == 0 || states.pallet_events != events_seen_ || states.answered < answered_)
    return;
  std::vector<HeldMission> held;
  for (const warehouse_msgs::VehicleState& state : states.vehicles)
    if (state.state != warehouse_msgs::VehicleState::FAULT)
      for (const std::int64_t mission : {state.mission_id, state.next_mission_id})
        if (mission >= 0)
          held.push_back({state.vehicle, static_cast<MissionId>(mission), map_processing::kNoNode});
  for (const std::string& change : planner_->reconcile(held))
    ROS_WARN_STREAM("mission_planner: " << change);
}

std::optional<warehouse_msgs::GetMissionRecord::Response> MissionPlannerRos::takeRecord()
{
  warehouse_msgs::GetMissionRecord record;
  record.request.after = events_seen_;
  if (!record_client_.isValid())  // a persistent connection: it needs making again once the scheduler restarts
    record_client_ = nh_.serviceClient<warehouse_msgs::GetMissionRecord>("mission_record", true);
  if (!record_client_.call(record))
  {
    if (events_seen_ > 0 || answered_ > 0)  // else a first start before the task scheduler: nothing to take
      ROS_WARN_STREAM_THROTTLE(10.0,
                               "mission_planner: the task scheduler's mission_record does not answer; "
                               "the pallet events after "
                                 << events_seen_ << " wait for it");
    return std::nullopt;
  }
  for (const warehouse_msgs::PalletEvent& event : record.response.events)
    takeInOrder(event);
  std::vector<HeldMission> held;
  for (const warehouse_msgs::Assignment& a : record.response.held)
    held.push_back({a.vehicle, static_cast<MissionId>(a.mission.id), graph_->findStation(a.mission.input_station)});
  // The record is as of its events; with an answer of ours on its way it would show those missions as lost.
  if (events_seen_ == record.response.pallet_events && answered_ == 0)
    for (const std::string& change : planner_->reconcile(held))
      ROS_INFO_STREAM("mission_planner: from the record: " << change);
  return record.response;
}

void MissionPlannerRos::answerPending()
{
  if (!planner_ || !pending_)
    return;
  // The events these states follow are on their way, or lost (sent while this planner was down, or dropped by a
  // full queue): the scheduler's record has them either way.
  if (events_seen_ < pending_->pallet_events)
    takeRecord();
  if (events_seen_ < pending_->pallet_events)
    return;  // the scheduler did not answer: the live events may still come
  const warehouse_msgs::VehicleStateArray states = *pending_;
  pending_.reset();
  updateVehicles(states);
  answered_ = states.revision;
  const std::vector<Dispatch> dispatched = waitingForFleet(states) ? std::vector<Dispatch>{} : planner_->dispatch();
  last_answer_ = std::make_pair(publishAssignments(dispatched, answered_), publishStatus(answered_));
}

void MissionPlannerRos::onPalletEvent(const warehouse_msgs::PalletEvent& event)
{
  if (!planner_)
    return;
  if (event.seq == 0)  // unnumbered: taken as it comes
  {
    apply(event);
    publishStatus();
    return;
  }
  if (event.seq > events_seen_ + 1)
    takeRecord();  // some were lost on the way (a full queue, a restart): the scheduler has them
  takeInOrder(event);
  // Numbered events are answered with the states that follow them, in one go.
  answerPending();
}

void MissionPlannerRos::takeInOrder(const warehouse_msgs::PalletEvent& event)
{
  if (event.seq != events_seen_ + 1)
    return;  // one taken already (live and from the record), or one a gap keeps back
  apply(event);
  events_seen_ = event.seq;
}

void MissionPlannerRos::apply(const warehouse_msgs::PalletEvent& event)
{
  if (event.mission_id < 0)
    return;
  const MissionId id = static_cast<MissionId>(event.mission_id);
  try
  {
    if (event.kind == warehouse_msgs::PalletEvent::PICKED)
    {
      if (planner_->book().state(id) == MissionState::Pending)  // a predecessor's mission, in a replay
        planner_->adopt({event.vehicle, id, map_processing::kNoNode});
      planner_->picked(id);
    }
    else if (event.kind == warehouse_msgs::PalletEvent::DELIVERED)
      planner_->delivered(id);
    else if (event.kind == warehouse_msgs::PalletEvent::RETURNED)
      planner_->returned(id);
    else if (event.kind == warehouse_msgs::PalletEvent::STRANDED)
    {
      ROS_WARN_STREAM("mission_planner: mission " << id << " is done again: " << event.reason);
      planner_->stranded(id, event.reason);
    }
  }
  catch (const std::exception& e)  // a duplicate or out-of-order event, an unknown mission: say so, keep going
  {
    ROS_WARN_STREAM("mission_planner: ignoring pallet event: " << e.what());
  }
}

void MissionPlannerRos::replan()
{
  const std::vector<Dispatch> dispatched = planner_->dispatch();
  if (dispatched.empty())
    return;
  publishAssignments(dispatched, 0);
  publishStatus();
}

warehouse_msgs::AssignmentArray MissionPlannerRos::publishAssignments(const std::vector<Dispatch>& dispatched,
                                                                      std::uint64_t answers)
{
  warehouse_msgs::AssignmentArray message;
  message.header.stamp = ros::Time::now();
  message.answers = answers;
  message.method = planner_->strategy().name();
  for (const Dispatch& d : dispatched)
  {
    warehouse_msgs::Assignment assignment;
    assignment.vehicle = d.vehicle;
    assignment.mission = toMessage(planner_->book().plan().missions[d.mission]);
    assignment.mission.input_station = graph_->node(d.input).name;
    assignment.cost = d.cost;
    assignment.deliverable = planner_->book().mayDeliver(d.mission);
    message.assignments.push_back(assignment);
  }
  assignments_pub_.publish(message);
  return message;
}

warehouse_msgs::MissionStatus MissionPlannerRos::publishStatus(std::uint64_t answers)
{
  const OrderBook& book = planner_->book();
  warehouse_msgs::MissionStatus status;
  status.header.stamp = ros::Time::now();
  status.answers = answers;
  status.pending = static_cast<std::uint32_t>(book.count(MissionState::Pending));
  status.assignable = static_cast<std::uint32_t>(book.assignable().size());
  status.active = static_cast<std::uint32_t>(book.count(MissionState::Assigned) + book.count(MissionState::Picked));
  status.done = static_cast<std::uint32_t>(book.count(MissionState::Delivered));
  status.undeliverable = static_cast<std::uint32_t>(book.count(MissionState::Undeliverable));
  for (const Mission& mission : book.plan().missions)
  {
    const MissionState state = book.state(mission.id);
    if (state == MissionState::Pending)
      status.missions_pending.push_back(toMessage(mission));
    if ((state == MissionState::Assigned || state == MissionState::Picked) && book.mayDeliver(mission.id))
      status.deliverable.push_back(static_cast<std::uint32_t>(mission.id));
    if (state == MissionState::Undeliverable)
    {
      if (logged_undeliverable_.insert(mission.id).second)
        ROS_WARN_STREAM("mission_planner: mission " << mission.id << " (" << mission.pallet_type << " for "
                                                    << mission.truck
                                                    << ") is undeliverable: " << book.reason(mission.id));
      status.undeliverable_ids.push_back(static_cast<std::uint32_t>(mission.id));
      status.undeliverable_reasons.push_back(book.reason(mission.id));
    }
  }
  status_pub_.publish(status);
  return status;
}

}  // namespace mission_planner
