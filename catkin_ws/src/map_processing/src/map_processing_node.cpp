#include <ros/ros.h>

#include "map_processing/map_processing_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "map_processing");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    map_processing::MapProcessingRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("map_processing: " << e.what());
    return 1;
  }
  return 0;
}
