<?xml version="1.0"?>
<package format="3">
  <name>warehouse_model</name>
  <version>0.1.0</version>
  <description>The warehouse's domain model, ROS-free, shared by both simulators and warehouse_status: deliveries, the lift rules, each truck's loading order, a run's Table III figures and its lower bounds (and, in a library of its own, the figures as their message).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>map_processing</depend>
  <depend>mission_planner</depend>
  <depend>warehouse_msgs</depend>
  <test_depend>rosunit</test_depend>
</package>
