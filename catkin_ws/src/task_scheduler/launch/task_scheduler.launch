<!-- Routing and supervision behind the GoTo TCP port. -->
<launch>
  <arg name="supervisor" default="tpg"/>
  <arg name="vehicles" default="0"/>
  <arg name="rest_at_work" default="true" doc="tpg: a vehicle stays where its last work was (a dead-end station or
       truck) instead of driving back to its dock, and is moved on when another plan needs the place"/>
  <arg name="address" default="127.0.0.1"/>
  <arg name="port" default="7373"/>
  <arg name="fleet_key_file" default="" doc="the GoTo fleet key file (64 hex digits); empty: a local one, $ROS_HOME/goto_fleet.key, created if absent"/>
  <arg name="respawn" default="false" doc="start the node again when it dies: it replays its journal and goes on
       where it stopped (the vehicles reconnect to the same port); false: its death ends the launch"/>
  <!-- One journal per launch (relative: under the ROS log directory): a respawned node finds it, a new launch
       starts afresh. -->
  <arg name="journal_file" default="task_scheduler-$(anon journal).journal"/>
  <node pkg="task_scheduler" type="task_scheduler_node" name="task_scheduler" output="screen"
        required="$(eval not respawn)" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find task_scheduler)/config/default.yaml"/>
    <param name="supervisor" value="$(arg supervisor)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="tpg_rest_at_work" value="$(arg rest_at_work)"/>
    <param name="address" value="$(arg address)"/>
    <param name="port" value="$(arg port)"/>
    <param name="journal_file" value="$(arg journal_file)"/>
    <!-- goto_key local prints the local key's path, creating the key first: before any node starts. -->
    <param if="$(eval fleet_key_file == '')" name="fleet_key_file" command="$(find goto_protocol)/scripts/goto_key local"/>
    <param unless="$(eval fleet_key_file == '')" name="fleet_key_file" value="$(arg fleet_key_file)"/>
  </node>
</launch>
