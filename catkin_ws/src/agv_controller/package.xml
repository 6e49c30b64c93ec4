<?xml version="1.0"?>
<package format="3">
  <name>agv_controller</name>
  <version>0.1.0</version>
  <description>Per-vehicle path following, lift control and localisation (EKF, tf2).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>warehouse_geometry</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <test_depend>rosunit</test_depend>
</package>
