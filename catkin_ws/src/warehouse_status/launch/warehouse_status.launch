<!-- warehouse_status: the warehouse's state from the other modules' events; status, status_metrics,
     warehouse_status/markers; the progress line when headless; the report at completion. -->
<launch>
  <arg name="headless" default="true"/>
  <arg name="report_dir" default=""/>
  <arg name="report_name" default="report"/>
  <arg name="scenario" default=""/>
  <arg name="exit_when_done" default="false" doc="end the launch once every pallet is delivered"/>
  <arg name="duration" default="0" doc="a lifelong run: it ends at this simulated s, with its rates on status_lifelong; 0: once the order is done"/>
  <arg name="warmup" default="-1" doc="lifelong: s left out of the rates at the start; -1: a sixth of the run"/>
  <node pkg="warehouse_status" type="warehouse_status_node" name="warehouse_status" output="screen"
        required="$(arg exit_when_done)">
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <rosparam command="load" file="$(find warehouse_status)/config/default.yaml"/>
    <param name="headless" value="$(arg headless)"/>
    <param name="report_dir" value="$(arg report_dir)"/>
    <param name="report_name" value="$(arg report_name)"/>
    <param name="scenario_dir" value="$(arg scenario)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <param name="warmup_s" value="$(arg warmup)"/>
  </node>
</launch>
