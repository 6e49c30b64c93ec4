<!-- One vehicle's on-board stack: agv_controller and goto_bridge in namespace /$(arg vehicle).
     The driver (ode_simulator or a real robot's) offers the topics of docs/vehicle_topics.md there.
     Include once per vehicle: <include file="$(find vehicle_bringup)/launch/vehicle.launch">
     <arg name="vehicle" value="agv_1"/></include> -->
<launch>
  <arg name="vehicle" doc="the vehicle id the scheduler knows (agv_1, agv_2, ...); also the namespace"/>
  <arg name="host" default="127.0.0.1" doc="the scheduler's GoTo address"/>
  <arg name="port" default="7373" doc="the scheduler's GoTo port; 0: read from port_param"/>
  <arg name="port_param" default="/task_scheduler/bound_port" doc="with port 0: where the scheduler publishes its port"/>
  <arg name="controller_config" default="$(find agv_controller)/config/default.yaml"/>
  <arg name="bridge_config" default="$(find goto_bridge)/config/default.yaml"/>
  <arg name="output" default="log"/>
  <arg name="key_file" default="" doc="this vehicle's own GoTo key file (goto_key derive); a real robot holds this one"/>
  <arg name="fleet_key_file" default="" doc="or the fleet key file; both empty: the local fleet key, $ROS_HOME/goto_fleet.key, created if absent"/>
  <arg name="local_key" value="$(eval key_file == '' and fleet_key_file == '')"/>

  <group ns="$(arg vehicle)">
    <node pkg="agv_controller" type="agv_controller_node" name="agv_controller" output="$(arg output)" required="false">
      <rosparam command="load" file="$(arg controller_config)"/>
    </node>
    <!-- A bridge that dies comes back: a new session, and the scheduler sends the commands under way again. -->
    <node pkg="goto_bridge" type="goto_bridge_node" name="goto_bridge" output="$(arg output)" respawn="true"
          respawn_delay="1">
      <rosparam command="load" file="$(arg bridge_config)"/>
      <param name="vehicle_id" value="$(arg vehicle)"/>
      <param name="host" value="$(arg host)"/>
      <param name="port" value="$(arg port)"/>
      <param name="port_param" value="$(arg port_param)"/>
      <param name="key_file" value="$(arg key_file)"/>
      <param if="$(arg local_key)" name="fleet_key_file" command="$(find goto_protocol)/scripts/goto_key local"/>
      <param unless="$(arg local_key)" name="fleet_key_file" value="$(arg fleet_key_file)"/>
    </node>
  </group>
</launch>
