<?xml version="1.0"?>
<package format="3">
  <name>warehouse_status</name>
  <version>0.1.0</version>
  <description>Warehouse status: vehicles, stations, trucks, missions, Table III metrics, rviz markers, reports and bag analysis.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rosunit</test_depend>
</package>
