<?xml version="1.0"?>
<package format="3">
  <name>ode_simulator</name>
  <version>0.1.0</version>
  <description>ODE physics world of Kiva-like AGVs, pallets and walls (the paper's USARSim role).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>pkg-config</build_depend>
  <depend>geometry_msgs</depend>
  <depend>libode-dev</depend>
  <depend>map_processing</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>warehouse_geometry</depend>
  <depend>warehouse_model</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <exec_depend>roslaunch</exec_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
