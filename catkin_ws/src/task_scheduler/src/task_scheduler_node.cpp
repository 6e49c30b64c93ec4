#include <ros/ros.h>

#include "task_scheduler/task_scheduler_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "task_scheduler");
  ros::NodeHandle nh, private_nh("~");
  try
  {
    task_scheduler::TaskSchedulerRos node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("task_scheduler: " << e.what());
    return 1;
  }
  return 0;
}
