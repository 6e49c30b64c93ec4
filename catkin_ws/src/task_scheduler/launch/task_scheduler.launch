<!-- Routing and supervision behind the GoTo TCP port. -->
<launch>
  <arg name="supervisor" default="tpg"/>
  <arg name="vehicles" default="0"/>
  <arg name="address" default="127.0.0.1"/>
  <arg name="port" default="7373"/>
  <arg name="fleet_key_file" default="" doc="the GoTo fleet key file (64 hex digits); empty: a local one, $ROS_HOME/goto_fleet.key, created if absent"/>
  <node pkg="task_scheduler" type="task_scheduler_node" name="task_scheduler" output="screen" required="true">
    <rosparam command="load" file="$(find task_scheduler)/config/default.yaml"/>
    <param name="supervisor" value="$(arg supervisor)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="address" value="$(arg address)"/>
    <param name="port" value="$(arg port)"/>
    <!-- goto_key local prints the local key's path, creating the key first: before any node starts. -->
    <param if="$(eval fleet_key_file == '')" name="fleet_key_file" command="$(find task_scheduler)/scripts/goto_key local"/>
    <param unless="$(eval fleet_key_file == '')" name="fleet_key_file" value="$(arg fleet_key_file)"/>
  </node>
</launch>
