#include <ros/ros.h>

#include <exception>

#include "ode_simulator/ode_simulator_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ode_simulator");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try
  {
    ode_simulator::OdeSimulatorRos node(nh, private_nh, ode_simulator::loadNodeParams(private_nh));
    node.run();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("ode_simulator: " << e.what());
    return 1;
  }
  return 0;
}
