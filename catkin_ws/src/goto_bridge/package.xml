<?xml version="1.0"?>
<package format="3">
  <name>goto_bridge</name>
  <version>0.1.0</version>
  <description>On-vehicle TCP bridge between the scheduler's GoTo interface and agv_controller.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>boost</depend>
  <depend>geometry_msgs</depend>
  <depend>goto_protocol</depend>
  <depend>roscpp</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <test_depend>rosunit</test_depend>
</package>
