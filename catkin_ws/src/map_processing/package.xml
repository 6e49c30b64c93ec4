<?xml version="1.0"?>
<package format="3">
  <name>map_processing</name>
  <version>0.1.0</version>
  <description>MapInfo MIF/MID floorplans to the warehouse lane graph: stations, intersections,
    docks, lanes with capacities; shortest and k-shortest paths.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
</package>
