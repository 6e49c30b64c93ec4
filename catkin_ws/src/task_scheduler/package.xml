<?xml version="1.0"?>
<package format="3">
  <name>task_scheduler</name>
  <version>0.1.0</version>
  <description>Routing and the centralised supervisor (modified Banker's algorithm) behind the GoTo TCP interface of goto_protocol (paper Section VI).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>goto_protocol</depend>
  <depend>map_processing</depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <test_depend>rosunit</test_depend>
</package>
