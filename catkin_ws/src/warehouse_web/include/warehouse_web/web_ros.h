#pragma once
/// The node: the warehouse's topics into the live state (message_json.h, live_state.h), the page's actions to the
/// planner's services, and the server (web_server.h). Works beside a bag played back too: the page then shows the
/// recorded run, and its actions answer 503 (no planner to ask).
#include <ros/ros.h>
#include <warehouse_msgs/CollisionEvent.h>
#include <warehouse_msgs/MissionList.h>
#include <warehouse_msgs/MissionStatus.h>
#include <warehouse_msgs/OrderResult.h>
#include <warehouse_msgs/VehicleNames.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>

#include "warehouse_web/live_state.h"
#include "warehouse_web/message_json.h"
#include "warehouse_web/web_params.h"
#include "warehouse_web/web_server.h"

namespace warehouse_web
{
/// The node's parameters (~address ...), checked; a token made up when one is needed and none is given.
/// @throws std::invalid_argument "<full name>: what is wrong"
WebParams loadWebParams(const ros::NodeHandle& private_nh);

class WebRos
{
public:
  /// Starts listening at once. @throws std::invalid_argument (parameters), std::runtime_error (cannot listen, no page)
  WebRos(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  const WebServer& server() const { return *server_; }

private:
  double elapsed();  ///< s since the first message with a clock running (the run's time)
  void onGraph(const warehouse_msgs::WarehouseGraph& graph);
  void onGrid(const nav_msgs::OccupancyGrid& grid);
  void onVehicles(const warehouse_msgs::VehicleStateArray& states);
  void onStatus(const warehouse_msgs::WarehouseStatus& status);
  void onMissions(const warehouse_msgs::MissionList& list);
  void onMissionStatus(const warehouse_msgs::MissionStatus& status);
  void onOrderResult(const warehouse_msgs::OrderResult& result);
  void onCollision(const warehouse_msgs::CollisionEvent& collision);
  void onOutOfService(const warehouse_msgs::VehicleNames& names);
  /// The page's actions, on the server's action thread.
  ActionResult submitOrder(const std::string& xml);
  ActionResult setInService(const std::string& vehicle, bool in_service);

  WebParams params_;
  LiveState state_;
  std::mutex clock_mutex_;
  double start_s_ = -1.0;
  std::map<std::uint32_t, warehouse_msgs::Mission> missions_;  ///< every mission seen, for the trucks' next pallets
  std::atomic<int> orders_sent_{0};
  ros::ServiceClient submit_client_, service_client_;
  std::vector<ros::Subscriber> subscribers_;
  std::unique_ptr<WebServer> server_;
};

}  // namespace warehouse_web
