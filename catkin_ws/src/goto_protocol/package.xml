<?xml version="1.0"?>
<package format="3">
  <name>goto_protocol</name>
  <version>0.1.0</version>
  <description>The GoTo TCP protocol between the scheduler and its vehicles, ROS-free: codec, sessions, authentication, Boost.Asio server and client, and the goto_key tool (paper Section VI).</description>
  <maintainer email="dev@warehouse-automation.example">Warehouse automation developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>openssl</depend>
  <test_depend>rosunit</test_depend>
</package>
