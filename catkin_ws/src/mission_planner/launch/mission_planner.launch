<!-- Missions of one scenario's truck orders, assigned to vehicles as they become idle. -->
<launch>
  <arg name="scenario" default="$(find mission_planner)/../../../orders/s1"/>
  <arg name="method" default="munkres_sa"/>
  <arg name="release" default="on_group_done"/>
  <node pkg="mission_planner" type="mission_planner_node" name="mission_planner" output="screen" required="true">
    <rosparam command="load" file="$(find mission_planner)/config/default.yaml"/>
    <param name="scenario_dir" value="$(arg scenario)"/>
    <param name="method" value="$(arg method)"/>
    <param name="release" value="$(arg release)"/>
  </node>
</launch>
