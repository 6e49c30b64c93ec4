<?xml version="1.0"?>
<package format="3">
  <name>warehouse_geometry</name>
  <version>0.1.0</version>
  <description>The plane every package shares, header-only and ROS-free: Point2, Pose2 (x, y, yaw), their operations and the angle wrap. One type per concept for the controller, the simulators and the map pipeline.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rosunit</test_depend>
</package>
