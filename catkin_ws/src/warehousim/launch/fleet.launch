<!-- The simulated fleet on the GoTo port, in lock-step virtual time; prints the run's figures. -->
<launch>
  <arg name="scenario" default="$(find warehousim)/../../../orders/s1"/>
  <arg name="vehicles" default="0"/>
  <arg name="host" default="127.0.0.1" doc="the scheduler's GoTo address (control.launch's goto_address, as this host reaches it)"/>
  <arg name="port" default="7373" doc="the scheduler's GoTo port; 0: read from port_param"/>
  <arg name="port_param" default="/task_scheduler/bound_port" doc="with port 0: where the scheduler publishes its port"/>
  <arg name="exit_when_done" default="true"/>
  <arg name="fleet_key_file" default="" doc="the GoTo fleet key file (64 hex digits); empty: a local one, $ROS_HOME/goto_fleet.key, created if absent"/>
  <arg name="key_dir" default="" doc="instead: a directory of the vehicles' own key files, agv_1.key, ..."/>
  <arg name="faults" default="" doc="vehicles that drive slower, stop a while, lose their link a while, restart their bridge or break down for good: agv_2:slow=0.5,agv_3:pause=150+100,agv_2:offline=100+20,agv_1:restart=60+20,agv_4:break=300"/>
  <arg name="real_time_factor" default="0" doc="virtual s per wall s at most (to watch it); 0: as fast as it goes"/>
  <arg name="sync_timeout_s" default="10" doc="how long (wall s) virtual time waits for the control side's answer
       before it goes on without (a node that died, say)"/>
  <arg name="params" default="" doc="a parameter file loaded over config/default.yaml: config/ode_calibrated.yaml
       for vehicles that accelerate and slow in bends as the ODE runs do (make calibrate)"/>
  <arg name="duration" default="0" doc="a lifelong run: it ends at this virtual s, with its rates on lifelong_metrics; 0: once the order is delivered"/>
  <arg name="warmup" default="-1" doc="lifelong: s left out of the rates at the start; -1: a sixth of the run"/>
  <arg name="load_length" default="0" doc="m, the load a vehicle carries, centred along it (map_processing's load_length)"/>
  <arg name="load_width" default="0" doc="m, across the vehicle"/>
  <arg name="local_key" value="$(eval fleet_key_file == '' and key_dir == '')"/>
  <node pkg="warehousim" type="warehousim_node" name="warehousim" output="screen" required="true">
    <rosparam command="load" file="$(find warehousim)/config/default.yaml"/>
    <rosparam if="$(eval params != '')" command="load" file="$(arg params)"/>
    <param name="scenario_dir" value="$(arg scenario)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="host" value="$(arg host)"/>
    <param name="port" value="$(arg port)"/>
    <param name="port_param" value="$(arg port_param)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="key_dir" value="$(arg key_dir)"/>
    <param name="faults" value="$(arg faults)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="sync_timeout_s" value="$(arg sync_timeout_s)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <param name="warmup_s" value="$(arg warmup)"/>
    <param name="load_length" value="$(arg load_length)"/>
    <param name="load_width" value="$(arg load_width)"/>
    <param if="$(arg local_key)" name="fleet_key_file" command="$(find goto_protocol)/scripts/goto_key local"/>
    <param unless="$(arg local_key)" name="fleet_key_file" value="$(arg fleet_key_file)"/>
  </node>
</launch>
