<!-- Routing and supervision behind the GoTo TCP port. -->
<launch>
  <arg name="supervisor" default="tpg"/>
  <arg name="vehicles" default="0"/>
  <arg name="address" default="127.0.0.1"/>
  <arg name="port" default="7373"/>
  <node pkg="task_scheduler" type="task_scheduler_node" name="task_scheduler" output="screen" required="true">
    <rosparam command="load" file="$(find task_scheduler)/config/default.yaml"/>
    <param name="supervisor" value="$(arg supervisor)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="address" value="$(arg address)"/>
    <param name="port" value="$(arg port)"/>
  </node>
</launch>
