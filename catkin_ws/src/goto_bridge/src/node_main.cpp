#include <ros/ros.h>

#include <exception>

#include "goto_bridge/bridge_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "goto_bridge");
  try
  {
    ros::NodeHandle private_nh("~");
    goto_bridge::BridgeRos node(ros::NodeHandle(), goto_bridge::loadBridgeParams(private_nh));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("goto_bridge: " << e.what());
    return 1;
  }
  return 0;
}
