<?xml version="1.0"?>
<package format="3">
  <name>warehouse_status</name>
  <version>0.1.0</version>
  <description>Warehouse status: vehicles, stations, trucks, missions, Table III metrics, rviz markers, reports and bag analysis.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <depend>geometry_msgs</depend>
  <depend>map_processing</depend>
  <depend>mission_planner</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>warehouse_model</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-rosbag</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
