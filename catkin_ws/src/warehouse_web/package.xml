<?xml version="1.0"?>
<package format="3">
  <name>warehouse_web</name>
  <version>0.1.0</version>
  <description>An operator's view in the browser: the live warehouse (floorplan, lanes, vehicles, stations, trucks, Table III metrics, alarms) over HTTP and WebSocket, truck orders and vehicles' service from the page.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>goto_protocol</depend>
  <depend>nav_msgs</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <exec_depend>mission_planner</exec_depend>
  <exec_depend>warehouse_status</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
