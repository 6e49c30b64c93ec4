#include "warehouse_web/web_ros.h"

#include <ros/package.h>
#include <warehouse_msgs/SetVehicleService.h>
#include <warehouse_msgs/SubmitOrder.h>
#include <warehouse_params/ros_source.h>
#include <boost/asio/ip/host_name.hpp>

#include <iostream>
#include <random>
#include <sstream>

namespace warehouse_web
{
namespace
{
std::string randomToken()
{
  std::random_device random;
  std::ostringstream out;
  for (int i = 0; i < 4; ++i)
    out << std::hex << random();
  return out.str();
}

/// The address to print: a wildcard one is reachable by this host's name.
std::string printedUrl(const WebParams& params, const WebServer& server)
{
  std::string url = server.url();
  if (params.address == "0.0.0.0" || params.address == "::")
  {
    const std::string wildcard = params.address == "::" ? "[::]" : "0.0.0.0";
    url.replace(url.find(wildcard), wildcard.size(), boost::asio::ip::host_name());
  }
  return url;
}

}  // namespace

WebParams loadWebParams(const ros::NodeHandle& private_nh)
{
  WebParams params;
  warehouse_params::readStrictly(private_nh, params, {"bound_port", "url"});
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  if (params.www_dir.empty())
    params.www_dir = ros::package::getPath("warehouse_web") + "/www";
  if (!params.loopback() && params.token.empty())
    params.token = randomToken();
  return params;
}

WebRos::WebRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : params_(loadWebParams(private_nh)), state_(static_cast<std::size_t>(params_.alarm_limit))
{
  submit_client_ = nh.serviceClient<warehouse_msgs::SubmitOrder>("submit_order");
  service_client_ = nh.serviceClient<warehouse_msgs::SetVehicleService>("set_vehicle_service");
  subscribers_ = {
    nh.subscribe("warehouse_graph", 1, &WebRos::onGraph, this),
    nh.subscribe("map", 1, &WebRos::onGrid, this),
    nh.subscribe("vehicle_states", 16, &WebRos::onVehicles, this),
    nh.subscribe("warehouse_status", 4, &WebRos::onStatus, this),
    nh.subscribe("warehouse_status/missions", 1, &WebRos::onMissions, this),
    nh.subscribe("mission_status", 16, &WebRos::onMissionStatus, this),
    nh.subscribe("order_results", 16, &WebRos::onOrderResult, this),
    nh.subscribe("collisions", 64, &WebRos::onCollision, this),
    nh.subscribe("vehicles_out_of_service", 1, &WebRos::onOutOfService, this),
  };
  WebBackend backend;
  backend.map_json = [this] { return state_.mapJson(); };
  backend.state_json = [this] { return state_.stateJson(); };
  backend.revision = [this] { return state_.revision(); };
  backend.submit_order = [this](const std::string& xml) { return submitOrder(xml); };
  backend.set_in_service = [this](const std::string& vehicle, bool in_service)
  { return setInService(vehicle, in_service); };
  server_ = std::make_unique<WebServer>(params_, std::move(backend), StaticFiles(params_.www_dir));
  const std::string url = printedUrl(params_, *server_);
  ros::NodeHandle(private_nh).setParam("bound_port", static_cast<int>(server_->port()));
  ros::NodeHandle(private_nh).setParam("url", url);
  ROS_INFO_STREAM("warehouse_web: the operator's page is at " << url);
}

double WebRos::elapsed()
{
  const double now = ros::Time::now().toSec();
  std::lock_guard<std::mutex> lock(clock_mutex_);
  if (start_s_ < 0.0 && now > 0.0)
    start_s_ = now;
  return start_s_ < 0.0 ? 0.0 : now - start_s_;
}

void WebRos::onGraph(const warehouse_msgs::WarehouseGraph& graph)
{
  state_.setGraph(graphJson(graph));
}

void WebRos::onGrid(const nav_msgs::OccupancyGrid& grid)
{
  state_.setFloor(floorJson(grid));
}

void WebRos::onVehicles(const warehouse_msgs::VehicleStateArray& states)
{
  state_.setVehicles(elapsed(), vehiclesJson(states));
}

void WebRos::onStatus(const warehouse_msgs::WarehouseStatus& status)
{
  state_.setTime(elapsed());
  state_.setStatus(statusJson(status, missions_));
}

void WebRos::onMissions(const warehouse_msgs::MissionList& list)
{
  for (const warehouse_msgs::Mission& mission : list.missions)
    missions_[mission.id] = mission;
}

void WebRos::onMissionStatus(const warehouse_msgs::MissionStatus& status)
{
  for (const warehouse_msgs::Mission& mission : status.missions_pending)
    missions_[mission.id] = mission;
  std::map<std::int64_t, std::string> undeliverable;
  for (std::size_t k = 0; k < status.undeliverable_ids.size(); ++k)
    undeliverable[status.undeliverable_ids[k]] =
      k < status.undeliverable_reasons.size() ? status.undeliverable_reasons[k] : "";
  state_.setUndeliverable(elapsed(), undeliverable);
}

void WebRos::onOrderResult(const warehouse_msgs::OrderResult& result)
{
  if (!result.accepted)
    state_.alarm({elapsed(), "refused", "", "truck order " + result.source + " refused: " + result.reason});
}

void WebRos::onCollision(const warehouse_msgs::CollisionEvent& collision)
{
  std::ostringstream text;
  text.precision(3);
  text << "collision: " << collision.a << " and " << collision.b << " at (" << collision.position.x << ", "
       << collision.position.y << ")";
  state_.alarm({elapsed(), "collision", collision.a, text.str()});
}

void WebRos::onOutOfService(const warehouse_msgs::VehicleNames& names)
{
  state_.setOutOfService({names.vehicles.begin(), names.vehicles.end()});
}

ActionResult WebRos::submitOrder(const std::string& xml)
{
  if (!submit_client_.waitForExistence(ros::Duration(params_.service_wait_s)))
    return {ActionResult::Outcome::Unavailable, "no mission planner offers submit_order (a recorded run?)", {}};
  warehouse_msgs::SubmitOrder call;
  call.request.order.source = "web-" + std::to_string(++orders_sent_);
  call.request.order.xml = xml;
  if (!submit_client_.call(call))
    return {ActionResult::Outcome::Unavailable, "submit_order did not answer", {}};
  if (!call.response.accepted)
  {
    state_.alarm(
      {elapsed(), "refused", "", "truck order " + call.request.order.source + " refused: " + call.response.reason});
    return {ActionResult::Outcome::Refused, call.response.reason, {}};
  }
  return {ActionResult::Outcome::Done, "", call.response.mission_ids};
}

ActionResult WebRos::setInService(const std::string& vehicle, bool in_service)
{
  if (!service_client_.waitForExistence(ros::Duration(params_.service_wait_s)))
    return {ActionResult::Outcome::Unavailable, "no mission planner offers set_vehicle_service (a recorded run?)", {}};
  warehouse_msgs::SetVehicleService call;
  call.request.vehicle = vehicle;
  call.request.in_service = in_service;
  if (!service_client_.call(call))
    return {ActionResult::Outcome::Unavailable, "set_vehicle_service did not answer", {}};
  if (!call.response.ok)
    return {call.response.reason.rfind("unknown vehicle", 0) == 0 ? ActionResult::Outcome::NotFound
                                                                  : ActionResult::Outcome::Refused,
            call.response.reason,
            {}};
  state_.alarm({elapsed(), "service", vehicle,
                vehicle + (in_service ? " back in service" : " taken out of service") + " (operator)"});
  return {ActionResult::Outcome::Done, "", {}};
}

}  // namespace warehouse_web
