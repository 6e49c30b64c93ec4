<?xml version="1.0"?>
<package format="3">
  <name>warehousim</name>
  <version>0.1.0</version>
  <description>Discrete-event warehouse simulator on the GoTo protocol (the paper's WAREHOUSim), with batch runs.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>goto_protocol</depend>
  <depend>map_processing</depend>
  <depend>mission_planner</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>task_scheduler</depend>
  <depend>warehouse_model</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <!-- maps/generate.py writes the generated-hall suite's halls (standard library only) -->
  <test_depend>python3</test_depend>
  <test_depend>rosunit</test_depend>
</package>
