<!-- The whole warehouse: map_processing, mission_planner, task_scheduler and a simulated fleet on the
     GoTo port. Ends by itself when the order is complete and prints the metrics row.
     sim:=des is warehousim (discrete events, virtual time as fast as the machine allows);
     the ODE physics world (sim:=ode) arrives with ode_simulator, agv_controller and goto_bridge. -->
<launch>
  <arg name="sim" default="des"/>
  <arg name="map" default="$(find warehouse_bringup)/../../../maps/vmac2011.mif"/>
  <arg name="scenario" default="s1"/>
  <arg name="orders" default="$(find warehouse_bringup)/../../../orders/$(arg scenario)"/>
  <arg name="vehicles" default="0"/>
  <arg name="planner" default="munkres_sa"/>
  <arg name="supervisor" default="modified_banker"/>
  <arg name="release" default="on_group_done"/>
  <arg name="port" default="7373"/>
  <arg name="exit_when_done" default="true"/>
  <arg name="headless" default="true"/>
  <arg name="record" default="false"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find map_processing)/launch/map_processing.launch">
    <arg name="map" value="$(arg map)"/>
  </include>
  <include file="$(find mission_planner)/launch/mission_planner.launch">
    <arg name="scenario" value="$(arg orders)"/>
    <arg name="method" value="$(arg planner)"/>
    <arg name="release" value="$(arg release)"/>
  </include>
  <include file="$(find task_scheduler)/launch/task_scheduler.launch">
    <arg name="supervisor" value="$(arg supervisor)"/>
    <arg name="vehicles" value="$(arg vehicles)"/>
    <arg name="port" value="$(arg port)"/>
  </include>

  <group if="$(eval sim == 'des')">
    <include file="$(find warehousim)/launch/fleet.launch">
      <arg name="scenario" value="$(arg orders)"/>
      <arg name="vehicles" value="$(arg vehicles)"/>
      <arg name="port" value="$(arg port)"/>
      <arg name="exit_when_done" value="$(arg exit_when_done)"/>
    </include>
  </group>
  <group unless="$(eval sim == 'des')">
    <node pkg="rostopic" type="rostopic" name="no_such_simulator" required="true"
          args="echo -n 1 /sim_$(arg sim)_is_not_available_yet__use_sim_des"/>
  </group>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-o $(env PWD)/warehouse_$(arg scenario) -x '.*/scan' -a"/>
</launch>
