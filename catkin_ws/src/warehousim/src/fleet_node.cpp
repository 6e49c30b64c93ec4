#include <ros/ros.h>

#include "warehousim/fleet_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "warehousim");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    warehousim::FleetRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("warehousim: " << e.what());
    return 1;
  }
  return 0;
}
