#include <ros/ros.h>

#include "mission_planner/mission_planner_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "mission_planner");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    mission_planner::MissionPlannerRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("mission_planner: " << e.what());
    return 1;
  }
  return 0;
}
