<!-- The ODE physics world of a floorplan: every AGV offers the driver topics of docs/vehicle_topics.md
     under /agv_<i>/, the simulator publishes /clock (use_sim_time is set), /collisions,
     /sim_pallet_events and /ode_simulator/markers. -->
<launch>
  <arg name="map" default="$(find ode_simulator)/../../../maps/vmac2011.mif"/>
  <arg name="vehicles" default="0"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="laser" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="ode_simulator" type="ode_simulator" name="ode_simulator" output="screen" required="true">
    <rosparam command="load" file="$(find ode_simulator)/config/default.yaml"/>
    <param name="map" value="$(arg map)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="laser" value="$(arg laser)"/>
  </node>
</launch>
