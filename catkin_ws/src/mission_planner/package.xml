<?xml version="1.0"?>
<package format="3">
  <name>mission_planner</name>
  <version>0.1.0</version>
  <description>Truck orders to missions; assignment by rectangular Munkres refined by simulated annealing (paper Section V).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>pkg-config</build_depend>
  <depend>boost</depend>
  <depend>map_processing</depend>
  <depend>roscpp</depend>
  <depend>tinyxml2</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
