<!-- The ODE physics world of a floorplan: every AGV offers the driver topics of docs/vehicle_topics.md
     under /agv_<i>/, the simulator publishes /clock (use_sim_time is set), /collisions,
     /sim_pallet_events and /ode_simulator/markers. -->
<launch>
  <arg name="map" default="$(find ode_simulator)/../../../maps/vmac2011.mif"/>
  <arg name="vehicles" default="0"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="laser" default="true"/>
  <arg name="wait_for_controllers" default="false" doc="time starts once every vehicle's controller listens"/>
  <arg name="max_control_lag_s" default="0" doc="> 0: time waits for controllers this far behind"/>
  <arg name="clock_rate_hz" default="0" doc="/clock messages per simulated second (0: every step)"/>
  <arg name="pallet_length_m" default="1.2" doc="along the vehicle (a EUR pallet)"/>
  <arg name="pallet_width_m" default="0.8" doc="across the vehicle"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="ode_simulator" type="ode_simulator" name="ode_simulator" output="screen" required="true">
    <rosparam command="load" file="$(find ode_simulator)/config/default.yaml"/>
    <param name="map" value="$(arg map)"/>
    <param name="vehicles" value="$(arg vehicles)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="laser" value="$(arg laser)"/>
    <param name="wait_for_controllers" value="$(arg wait_for_controllers)"/>
    <param name="max_control_lag_s" value="$(arg max_control_lag_s)"/>
    <param name="clock_rate_hz" value="$(arg clock_rate_hz)"/>
    <param name="pallet_length_m" value="$(arg pallet_length_m)"/>
    <param name="pallet_width_m" value="$(arg pallet_width_m)"/>
  </node>
</launch>
