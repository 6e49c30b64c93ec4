<?xml version="1.0"?>
<package format="3">
  <name>warehouse_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions the warehouse modules exchange: each module's
    interface is the set of these it generates and receives.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rostest</test_depend>
</package>
