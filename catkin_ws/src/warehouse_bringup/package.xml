<?xml version="1.0"?>
<package format="3">
  <name>warehouse_bringup</name>
  <version>0.1.0</version>
  <description>Launch files of the whole warehouse system, and the system-level rostests of tests/.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>agv_controller</exec_depend>
  <exec_depend>warehouse_web</exec_depend>
  <exec_depend>vehicle_bringup</exec_depend>
  <exec_depend>goto_bridge</exec_depend>
  <exec_depend>map_processing</exec_depend>
  <exec_depend>mission_planner</exec_depend>
  <exec_depend>ode_simulator</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>task_scheduler</exec_depend>
  <exec_depend>warehouse_msgs</exec_depend>
  <exec_depend>warehouse_status</exec_depend>
  <exec_depend>warehousim</exec_depend>
  <test_depend>chromium</test_depend>
  <test_depend>python3-websocket</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>warehouse_msgs</test_depend>
</package>
