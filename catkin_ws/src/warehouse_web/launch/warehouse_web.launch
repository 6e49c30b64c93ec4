<!-- The operator's page: http://address:port/ (printed at start). Beside a running warehouse (warehouse.launch
     web:=true starts it) or a recorded bag played back (rosbag play with its clock option, and /use_sim_time true): the
     page then shows the recorded run, and its actions answer that no planner is there. -->
<launch>
  <arg name="address" default="127.0.0.1" doc="beyond loopback (e.g. 0.0.0.0) every request needs the token"/>
  <arg name="port" default="8080" doc="0: a free one (printed, and in ~bound_port)"/>
  <arg name="token" default="" doc="required beyond loopback; empty there: a random one, printed with the address"/>
  <node pkg="warehouse_web" type="warehouse_web_node" name="warehouse_web" output="screen">
    <param name="address" value="$(arg address)"/>
    <param name="port" value="$(arg port)"/>
    <param name="token" value="$(arg token)" type="str"/>
  </node>
</launch>
