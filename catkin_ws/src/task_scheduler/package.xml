<?xml version="1.0"?>
<package format="3">
  <name>task_scheduler</name>
  <version>0.1.0</version>
  <description>Routing and the centralised supervisor (modified Banker's algorithm) behind the GoTo TCP interface (paper Section VI).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>map_processing</depend>
  <depend>openssl</depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <depend>warehouse_msgs</depend>
  <test_depend>rosunit</test_depend>
</package>
