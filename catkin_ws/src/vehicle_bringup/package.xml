<?xml version="1.0"?>
<package format="3">
  <name>vehicle_bringup</name>
  <version>0.1.0</version>
  <description>One vehicle's on-board stack under roslaunch: agv_controller and goto_bridge in the vehicle's namespace (launch/vehicle.launch), and its end-to-end rostest.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>actionlib</build_depend>
  <build_depend>geometry_msgs</build_depend>
  <build_depend>move_base_msgs</build_depend>
  <build_depend>nav_msgs</build_depend>
  <build_depend>roscpp</build_depend>
  <build_depend>tf2_ros</build_depend>
  <build_depend>warehouse_msgs</build_depend>
  <depend>goto_protocol</depend>
  <exec_depend>agv_controller</exec_depend>
  <exec_depend>goto_bridge</exec_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
