#include <ros/ros.h>

#include "warehouse_web/web_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "warehouse_web");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    warehouse_web::WebRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("warehouse_web: " << e.what());
    return 1;
  }
  return 0;
}
