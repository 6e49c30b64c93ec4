<?xml version="1.0"?>
<package format="3">
  <name>map_processing</name>
  <version>0.1.0</version>
  <description>MapInfo MIF/MID floorplans to the warehouse lane graph: stations, intersections,
    docks, lanes with capacities; shortest and k-shortest paths.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>pkg-config</build_depend>
  <depend>boost</depend>
  <depend>geometry_msgs</depend>
  <depend>libcairo2-dev</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <depend>warehouse_geometry</depend>
  <depend>warehouse_msgs</depend>
  <depend>warehouse_params</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
