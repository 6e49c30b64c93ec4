<!-- The control system on its own: map_processing, mission_planner, task_scheduler (the GoTo server)
     and warehouse_status, for a host of its own; the fleet (warehousim's fleet.launch, or
     ode_simulator.launch and one vehicle_bringup/launch/vehicle.launch per vehicle, or real robots)
     connects to the GoTo port from wherever it runs. warehouse.launch is this plus a simulator.
     Across hosts: goto_address:= an address the vehicles reach (0.0.0.0: every interface; the
     default stays loopback only), and fleet_key_file:= the fleet key file every GoTo client's key
     comes from (the simulator's copy, or each robot's derived key, `goto_key derive`): the local
     default, $ROS_HOME/goto_fleet.key, is another key on every host. -->
<launch>
  <arg name="map" default="$(find warehouse_bringup)/../../../maps/vmac2011.mif"/>
  <arg name="scenario" default="s1"/>
  <arg name="orders" default="$(find warehouse_bringup)/../../../orders/$(arg scenario)"/>
  <arg name="vehicles" default="0"/>
  <arg name="planner" default="munkres_sa"/>
  <arg name="supervisor" default="tpg" doc="tpg, or the paper's family: modified_banker, banker, lookahead"/>
  <!-- With tpg the planner weighs time, with the Banker family distances (the paper's); it dispatches idle
       vehicles only (dispatch_busy: busy ones get their next mission early: slower over 120 generated halls, README). -->
  <arg name="dispatch_busy" default="false"/>
  <arg name="cost" default="$(eval 'time' if supervisor == 'tpg' else 'distance')"/>
  <!-- With tpg the next loading group of a truck may be fetched once its earlier pallets are all picked (on_pickup);
       the Banker family waits for the group to be delivered (on_group_done, the paper's). -->
  <arg name="release" default="$(eval 'on_pickup' if supervisor == 'tpg' else 'on_group_done')"/>
  <arg name="planner_respawn" default="false" doc="start mission_planner again when it dies mid-run (it recovers
       from the task scheduler's record); false: its death ends the launch (a bad order file must not loop)"/>
  <arg name="scheduler_respawn" default="false" doc="start task_scheduler again when it dies mid-run (it replays
       its journal); false: its death ends the launch"/>
  <arg name="goto_address" default="127.0.0.1" doc="the address the GoTo server listens on; 0.0.0.0: every interface"/>
  <arg name="port" default="0" doc="the GoTo port; 0: a free one, which the vehicles read from /task_scheduler/bound_port"/>
  <arg name="fleet_key_file" default="" doc="the GoTo fleet key file; empty: a local one, $ROS_HOME/goto_fleet.key,
       created if absent (goto_protocol/scripts/goto_key): give the path whenever the fleet runs elsewhere"/>
  <arg name="exit_when_done" default="true" doc="warehouse_status ends the launch once every pallet is delivered"/>
  <arg name="stream" default="0" doc="a lifelong run: truck orders arriving at random, this many pallets per hour on
       average (mission_planner's order_stream, submitted as a user would); 0: the order files only"/>
  <arg name="duration" default="0" doc="with stream: the run's simulated s (orders arrive until then, and it ends then)"/>
  <arg name="warmup" default="-1" doc="with stream: s left out of the rates at the start; -1: a sixth of the run"/>
  <arg name="stream_seed" default="1"/>
  <arg name="use_sim_time" default="true" doc="both simulators publish /clock; a real fleet: false"/>
  <arg name="headless" default="true"/>
  <arg name="motion_file" default="" doc="how the vehicles move, measured (config/ode_motion.yaml, which make calibrate
       writes): map_processing's vehicle_speed, lift times ..., published with the lane graph, from which the
       scheduler's timed plans, the planner's time costs and the lower bounds take it; empty: the nominal 0.5 m/s, 2 s lifts"/>
  <arg name="load_length" default="1.2" doc="m, the load the vehicles carry, centred along them (a EUR pallet: 1.2 x
       0.8); lanes, spacing and holds keep the larger of vehicle and load clear (0 x 0: the bare vehicle)"/>
  <arg name="load_width" default="0.8" doc="m, across the vehicle"/>
  <arg name="map_name" default="$(eval arg('map').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="report_dir" default="$(optenv ROS_HOME /tmp)/warehouse_status"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <!-- First, so it is listening when the others start: roslaunch starts nodes in this order. -->
  <include file="$(find warehouse_status)/launch/warehouse_status.launch">
    <arg name="headless" value="$(arg headless)"/>
    <arg name="report_dir" value="$(arg report_dir)"/>
    <arg name="report_name" value="$(arg map_name)_$(arg scenario)"/>
    <arg name="scenario" value="$(arg orders)"/>
    <arg name="exit_when_done" value="$(arg exit_when_done)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="warmup" value="$(arg warmup)"/>
  </include>

  <include file="$(find map_processing)/launch/map_processing.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="load_length" value="$(arg load_length)"/>
    <arg name="load_width" value="$(arg load_width)"/>
  </include>
  <include file="$(find mission_planner)/launch/mission_planner.launch">
    <arg name="scenario" value="$(arg orders)"/>
    <arg name="method" value="$(arg planner)"/>
    <arg name="release" value="$(arg release)"/>
    <arg name="dispatch_busy" value="$(arg dispatch_busy)"/>
    <arg name="cost" value="$(arg cost)"/>
    <arg name="respawn" value="$(arg planner_respawn)"/>
  </include>
  <include file="$(find task_scheduler)/launch/task_scheduler.launch">
    <arg name="supervisor" value="$(arg supervisor)"/>
    <arg name="vehicles" value="$(arg vehicles)"/>
    <arg name="address" value="$(arg goto_address)"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="fleet_key_file" value="$(arg fleet_key_file)"/>
    <arg name="respawn" value="$(arg scheduler_respawn)"/>
  </include>
  <!-- After the nodes' own defaults, so that it wins over them. -->
  <rosparam if="$(eval motion_file != '')" command="load" file="$(arg motion_file)"/>
  <group if="$(eval float(stream) > 0)">
    <!-- Required: a bad parameter (no duration) ends the launch with its reason. -->
    <node pkg="mission_planner" type="order_stream" name="order_stream" output="screen" required="true">
      <param name="pallets_per_hour" value="$(arg stream)"/>
      <param name="duration_s" value="$(arg duration)"/>
      <param name="seed" value="$(arg stream_seed)"/>
    </node>
  </group>
</launch>
