<?xml version="1.0"?>
<package format="3">
  <name>warehouse_params</name>
  <version>0.1.0</version>
  <description>Parameters declared once: every params struct's field list (visitFields) read strictly by its node (types checked, unknown keys refused, full names in the errors), held to its config yaml by a test, and set from flat parameter files.</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
