#include <ros/ros.h>

#include <exception>

#include "goto_bridge/bridge_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "goto_bridge");
  // Outside the try: the last NodeHandle's end shuts ROS down, and the FATAL below would be lost.
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try
  {
    // A bad key file throws from the first timer callback (the Bridge is made once the port is
    // known), through ros::spin().
    goto_bridge::BridgeRos node(nh, goto_bridge::loadBridgeParams(private_nh));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("goto_bridge: " << e.what());
    return 1;
  }
  return 0;
}
