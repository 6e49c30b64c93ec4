#include <ros/ros.h>

#include <exception>

#include "agv_controller/controller_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "agv_controller");
  try
  {
    ros::NodeHandle private_nh("~");
    agv_controller::ControllerRos node(ros::NodeHandle(), agv_controller::loadControllerParams(private_nh));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("agv_controller: " << e.what());
    return 1;
  }
  return 0;
}
