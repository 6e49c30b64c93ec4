<!-- The whole warehouse on one host: the control system (control.launch: map_processing,
     mission_planner, task_scheduler, warehouse_status) and a simulated fleet on the GoTo port.
     Ends by itself when the order is complete and prints the metrics row.
     sim:=ode (default) is the ODE physics world (ode_simulator) with one agv_controller and one
     goto_bridge per vehicle; sim:=des is warehousim (discrete events, virtual time as fast as the
     machine allows, the same figures as its batch runs).
     warehouse_status always runs (status, status_metrics, markers, report at completion);
     on several hosts, run control.launch, the simulator and the vehicles each on their own (README.md);
     rviz:=true opens rviz/warehouse.rviz; web:=true serves the operator's page (warehouse_web, address printed); record:=true records every topic (scans only with
     record_scans:=true) into warehouse_<map>_<scenario>_<start time>.bag in the current directory. -->
<launch>
  <arg name="sim" default="ode"/>
  <arg name="map" default="$(find warehouse_bringup)/../../../maps/vmac2011.mif"/>
  <arg name="scenario" default="s1"/>
  <arg name="orders" default="$(find warehouse_bringup)/../../../orders/$(arg scenario)"/>
  <arg name="vehicles" default="0"/>
  <arg name="stream" default="0" doc="a lifelong run: truck orders arriving at random, this many pallets per hour on
       average, after the order files' (mission_planner's order_stream); 0: the order files only"/>
  <arg name="duration" default="0" doc="with stream: the run's simulated s; it ends then, with its rates"/>
  <arg name="warmup" default="-1" doc="with stream: s left out of the rates at the start; -1: a sixth of the run"/>
  <arg name="stream_seed" default="1"/>
  <arg name="planner" default="munkres_sa"/>
  <arg name="supervisor" default="tpg" doc="tpg, or the paper's family: modified_banker, banker, lookahead"/>
  <!-- With tpg the planner weighs time, with the Banker family distances (the paper's); it dispatches idle
       vehicles only (dispatch_busy: busy ones get their next mission early: slower over 120 generated halls, README). -->
  <arg name="dispatch_busy" default="false"/>
  <arg name="cost" default="$(eval 'time' if supervisor == 'tpg' else 'distance')"/>
  <!-- With tpg the next loading group of a truck may be fetched once its earlier pallets are all picked (on_pickup);
       the Banker family waits for the group to be delivered (on_group_done, the paper's). -->
  <arg name="release" default="$(eval 'on_pickup' if supervisor == 'tpg' else 'on_group_done')"/>
  <arg name="planner_respawn" default="false" doc="start mission_planner again when it dies mid-run"/>
  <arg name="scheduler_respawn" default="false" doc="start task_scheduler again when it dies mid-run"/>
  <arg name="port" default="0" doc="the GoTo port; 0: a free one, which the vehicles read from /task_scheduler/bound_port"/>
  <arg name="des_port_param" default="/task_scheduler/bound_port" doc="des with port 0: where the fleet reads the
       GoTo port (a test may publish it there itself once it is ready for the fleet)"/>
  <arg name="exit_when_done" default="true"/>
  <arg name="fleet_key_file" default="" doc="the GoTo fleet key file, for the scheduler and the simulated vehicles;
       empty: a local one, $ROS_HOME/goto_fleet.key, created if absent (goto_protocol/scripts/goto_key)"/>
  <arg name="faults" default="" doc="des: vehicles that drive slower, stop a while, lose their link a while, restart their bridge or break down for good, agv_2:slow=0.5,agv_3:pause=150+100,agv_2:offline=100+20,agv_1:restart=60+20,agv_4:break=300"/>
  <arg name="des_sync_timeout_s" default="10" doc="des: how long (wall s) virtual time waits for the control side's
       answer before it goes on without"/>
  <arg name="des_params" default="" doc="des: a warehousim parameter file over its defaults, e.g.
       $(find warehousim)/config/ode_calibrated.yaml to predict the ODE run (with motion_file
       $(find warehouse_bringup)/config/ode_motion.yaml, so that the control side plans with the same motion)"/>
  <arg name="des_real_time_factor" default="0" doc="des: virtual s per wall s at most, to watch a run (rviz);
       0: as fast as it goes"/>
  <arg name="headless" default="true"/>
  <arg name="motion_file" default="$(eval find('warehouse_bringup') + '/config/ode_motion.yaml' if sim == 'ode' else '')"
       doc="control.launch's: with ode the motion make calibrate measured, with des none (the world moves as planned)"/>
  <arg name="real_time_factor" default="12" doc="ode: 1 = wall-clock pace, 0 = as fast as the simulator can (the
       controllers of a 4-vehicle fleet on 2 cores keep up with about 12: S1 with EUR pallets in 106 s of wall
       time, start-up included; where they cannot, time waits for them, see max_control_lag_s)"/>
  <arg name="max_control_lag_s" default="0.04" doc="ode: time waits for a controller this far (simulated s)
       behind, about one control period: as fast as the controllers keep up, never ahead of a starved one (at
       0.1, three periods, a loaded machine at 8x real time steered a vehicle into a wall)"/>
  <!-- What the vehicles carry, in both simulators: the lanes (map_processing), the scheduler's spacing and holds
       and the simulated world are all made for it. -->
  <arg name="pallet_length" default="1.2" doc="m, along the vehicle (a EUR pallet; 0: no load beyond the vehicle)"/>
  <arg name="pallet_width" default="0.8" doc="m, across the vehicle"/>
  <arg name="laser" default="false" doc="ode: simulate the laser scans"/>
  <arg name="record" default="false"/>
  <arg name="record_scans" default="false"/>
  <arg name="rviz" default="false"/>
  <arg name="web" default="false" doc="the operator's page in the browser (warehouse_web): its address is printed"/>
  <arg name="web_address" default="127.0.0.1" doc="where the page listens; beyond loopback it asks for a token"/>
  <arg name="web_port" default="8080" doc="0: a free one (printed, and in /warehouse_web/bound_port)"/>
  <arg name="web_token" default="" doc="the page's token beyond loopback; empty: a random one, printed"/>
  <arg name="map_name" default="$(eval arg('map').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="report_dir" default="$(optenv ROS_HOME /tmp)/warehouse_status"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find warehouse_bringup)/rviz/warehouse.rviz"/>
  <include if="$(arg web)" file="$(find warehouse_web)/launch/warehouse_web.launch">
    <arg name="address" value="$(arg web_address)"/>
    <arg name="port" value="$(arg web_port)"/>
    <arg name="token" value="$(arg web_token)"/>
  </include>

  <!-- rosbag names the bag <prefix>_<start time>.bag. The warehouse topics are named, not found
       with -a: rosbag subscribes to named topics at once but looks for others only after a second,
       by when virtual time has run on and the first (unlatched) assignments are gone. Before the
       control system, so it is listening when the others start: roslaunch starts nodes in order. -->
  <arg name="record_topics" default="/clock /rosout /warehouse_graph /map /lane_markers /assignments /mission_status
       /vehicle_states /pallet_events /collisions /sim_pallet_events /metrics /status_metrics /warehouse_status
       /warehouse_status/markers /warehouse_status/missions /accepted_orders /order_results /lifelong_metrics
       /status_lifelong"/>
  <node if="$(eval record and not record_scans)" pkg="rosbag" type="record" name="record"
        args="-o $(env PWD)/warehouse_$(arg map_name)_$(arg scenario) $(arg record_topics)"/>
  <node if="$(eval record and record_scans)" pkg="rosbag" type="record" name="record"
        args="-o $(env PWD)/warehouse_$(arg map_name)_$(arg scenario) -a"/>

  <!-- Sets /use_sim_time: both simulators publish /clock. -->
  <include file="$(find warehouse_bringup)/launch/control.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="orders" value="$(arg orders)"/>
    <arg name="vehicles" value="$(arg vehicles)"/>
    <arg name="stream" value="$(arg stream)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="warmup" value="$(arg warmup)"/>
    <arg name="stream_seed" value="$(arg stream_seed)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="supervisor" value="$(arg supervisor)"/>
    <arg name="dispatch_busy" value="$(arg dispatch_busy)"/>
    <arg name="cost" value="$(arg cost)"/>
    <arg name="release" value="$(arg release)"/>
    <arg name="planner_respawn" value="$(arg planner_respawn)"/>
    <arg name="scheduler_respawn" value="$(arg scheduler_respawn)"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="fleet_key_file" value="$(arg fleet_key_file)"/>
    <!-- With des, warehousim ends the run (its monitor has the last word); with ode, the status does. -->
    <arg name="exit_when_done" value="$(eval exit_when_done and sim == 'ode')"/>
    <arg name="headless" value="$(arg headless)"/>
    <arg name="map_name" value="$(arg map_name)"/>
    <arg name="report_dir" value="$(arg report_dir)"/>
    <arg name="motion_file" value="$(arg motion_file)"/>
    <arg name="load_length" value="$(arg pallet_length)"/>
    <arg name="load_width" value="$(arg pallet_width)"/>
  </include>

  <group if="$(eval sim == 'des')">
    <include file="$(find warehousim)/launch/fleet.launch">
      <arg name="scenario" value="$(arg orders)"/>
      <arg name="vehicles" value="$(arg vehicles)"/>
      <arg name="port" value="$(arg port)"/>
      <arg name="port_param" value="$(arg des_port_param)"/>
      <arg name="exit_when_done" value="$(arg exit_when_done)"/>
      <arg name="fleet_key_file" value="$(arg fleet_key_file)"/>
      <arg name="faults" value="$(arg faults)"/>
      <arg name="duration" value="$(arg duration)"/>
      <arg name="warmup" value="$(arg warmup)"/>
      <arg name="real_time_factor" value="$(arg des_real_time_factor)"/>
      <arg name="sync_timeout_s" value="$(arg des_sync_timeout_s)"/>
      <arg name="params" value="$(arg des_params)"/>
      <arg name="load_length" value="$(arg pallet_length)"/>
      <arg name="load_width" value="$(arg pallet_width)"/>
    </include>
  </group>
  <!-- The ODE physics world: the simulator is the vehicles' driver, and every vehicle runs its
       own stack (agv_controller and goto_bridge), as a real fleet would. -->
  <group if="$(eval sim == 'ode')">
    <include file="$(find ode_simulator)/launch/ode_simulator.launch">
      <arg name="map" value="$(arg map)"/>
      <arg name="vehicles" value="$(arg vehicles)"/>
      <arg name="real_time_factor" value="$(arg real_time_factor)"/>
      <arg name="laser" value="$(arg laser)"/>
      <arg name="wait_for_controllers" value="true"/>
      <arg name="max_control_lag_s" value="$(arg max_control_lag_s)"/>
      <arg name="clock_rate_hz" value="50"/>
      <arg name="pallet_length_m" value="$(arg pallet_length)"/>
      <arg name="pallet_width_m" value="$(arg pallet_width)"/>
    </include>
    <node pkg="warehouse_bringup" type="vehicle_fleet" name="vehicle_fleet" output="screen" required="true">
      <param name="vehicles" value="$(arg vehicles)"/>
      <param name="port" value="$(arg port)"/>
      <param name="fleet_key_file" value="$(arg fleet_key_file)"/>
    </node>
  </group>
  <group unless="$(eval sim in ('des', 'ode'))">
    <node pkg="rostopic" type="rostopic" name="no_such_simulator" required="true"
          args="echo -n 1 /sim_must_be_des_or_ode__not_$(arg sim)"/>
  </group>

</launch>
