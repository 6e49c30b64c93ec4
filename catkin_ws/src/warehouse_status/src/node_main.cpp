#include <ros/ros.h>

#include "warehouse_status/status_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "warehouse_status");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    warehouse_status::StatusRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("warehouse_status: " << e.what());
    return 1;
  }
  return 0;
}
