/// order_stream: truck orders arriving over time (order_stream.h's seeded stream), submitted to mission_planner's
/// submit_order as a user would, each at its arrival in ROS time (a simulator's clock): the lifelong mode through
/// the ROS graph, with either simulator. An order is never sent twice: when a call fails (the planner died or
/// restarted), the planner's latched accepted_orders says whether it had been accepted before it is sent again.
#include <map_processing/graph_conversion.h>
#include <ros/ros.h>
#include <warehouse_msgs/AcceptedOrders.h>
#include <warehouse_msgs/SubmitOrder.h>
#include <warehouse_msgs/WarehouseGraph.h>
#include <warehouse_params/fields.h>
#include <warehouse_params/ros_source.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "mission_planner/order_stream.h"

namespace mission_planner
{
/// Every field once, by the names of the node's parameters (here, not in the core's header: the node's alone).
template <typename P, typename Visit, warehouse_params::IsParams<P, StreamParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("pallets_per_hour", p.pallets_per_hour);
  visit("duration_s", p.duration_s);
  visit("max_stops", p.max_stops);
  visit("max_pallets_per_stop", p.max_pallets_per_stop);
  visit("seed", p.seed);
}
}  // namespace mission_planner

namespace
{
mission_planner::StreamParams loadStreamParams(const ros::NodeHandle& private_nh)
{
  mission_planner::StreamParams params;
  warehouse_params::readStrictly(private_nh, params, {});
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(private_nh.getNamespace() + "/" + invalid);
  return params;
}

class OrderStreamNode
{
public:
  OrderStreamNode(ros::NodeHandle& nh, const mission_planner::StreamParams& params) : nh_(nh), params_(params) {}

  /// Waits for the lane graph, then submits every order at its time; returns when all are sent (or on shutdown).
  void run()
  {
    const auto graph = ros::topic::waitForMessage<warehouse_msgs::WarehouseGraph>("warehouse_graph", nh_);
    if (!graph)
      return;
    const std::vector<mission_planner::TimedOrder> stream =
      mission_planner::generateStream(map_processing::fromMessage(*graph), params_);
    int pallets = 0;
    for (const mission_planner::TimedOrder& timed : stream)
      for (const mission_planner::TruckStop& stop : timed.order.stops)
        for (const mission_planner::PalletRequest& request : stop.pallets)
          pallets += request.quantity;
    ROS_INFO("order_stream: %zu orders (%d pallets) over %.0f s, %.1f pallets/h, seed %u", stream.size(), pallets,
             params_.duration_s, params_.pallets_per_hour, params_.seed);
    int accepted = 0, refused = 0;
    for (const mission_planner::TimedOrder& timed : stream)
    {
      while (ros::ok() && ros::Time::now().toSec() < timed.at)
        ros::WallDuration(0.002).sleep();  // ROS time may be a simulator's, far faster than the wall
      if (!ros::ok())
        return;
      (submit(timed.order) ? accepted : refused)++;
    }
    ROS_INFO("order_stream: all %zu orders sent: %d accepted, %d refused", stream.size(), accepted, refused);
  }

private:
  /// true if the planner accepted it (now, or before a call that failed).
  bool submit(const mission_planner::TruckOrder& order)
  {
    warehouse_msgs::SubmitOrder call;
    call.request.order.source = order.file;
    call.request.order.xml = mission_planner::toXml(order);
    for (int attempt = 0; ros::ok(); ++attempt)
    {
      if (attempt > 0 && wasAccepted(order.file))
        return true;
      if (!ros::service::waitForService("submit_order", ros::Duration(1.0)))
        continue;
      if (!ros::service::call("submit_order", call))
      {
        ROS_WARN_STREAM("order_stream: submit_order failed for " << order.file << ": trying again");
        continue;
      }
      if (!call.response.accepted)
        ROS_WARN_STREAM("order_stream: refused: " << call.response.reason);
      return call.response.accepted;
    }
    return false;
  }

  /// In the planner's latched list (a planner started again republishes the orders it kept).
  bool wasAccepted(const std::string& source)
  {
    const auto latest =
      ros::topic::waitForMessage<warehouse_msgs::AcceptedOrders>("accepted_orders", nh_, ros::Duration(2.0));
    return latest && std::any_of(latest->orders.begin(), latest->orders.end(),
                                 [&](const warehouse_msgs::TruckOrder& o) { return o.source == source; });
  }

  ros::NodeHandle& nh_;
  mission_planner::StreamParams params_;
};

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "order_stream");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    OrderStreamNode node(nh, loadStreamParams(private_nh));
    node.run();
    ros::waitForShutdown();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("order_stream: " << e.what());
    return 1;
  }
  return 0;
}
