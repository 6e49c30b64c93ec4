<!-- Missions of one scenario's truck orders, assigned to vehicles as they become idle. -->
<launch>
  <arg name="scenario" default="$(find mission_planner)/../../../orders/s1"/>
  <arg name="method" default="munkres_sa"/>
  <arg name="release" default="on_pickup" doc="on_pickup: a truck's next loading group may be fetched once its earlier
       pallets are all picked; on_group_done (the paper's): once they are delivered"/>
  <arg name="dispatch_busy" default="false" doc="give a busy vehicle its next mission (false: the paper's, idle only)"/>
  <arg name="cost" default="time" doc="what a pair costs: time, or distance (the paper's)"/>
  <arg name="respawn" default="false" doc="start the node again when it dies: it takes the pallet events it missed
       and the missions the vehicles hold from the task scheduler (service mission_record); false: its death ends
       the launch"/>
  <node pkg="mission_planner" type="mission_planner_node" name="mission_planner" output="screen"
        required="$(eval not respawn)" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find mission_planner)/config/default.yaml"/>
    <param name="scenario_dir" value="$(arg scenario)"/>
    <param name="method" value="$(arg method)"/>
    <param name="release" value="$(arg release)"/>
    <param name="dispatch_busy" value="$(arg dispatch_busy)"/>
    <param name="cost" value="$(arg cost)"/>
    <!-- One file per launch: a planner started again (respawn) plans the orders accepted while running again. -->
    <param name="accepted_orders_file" value="mission_planner-$(anon accepted_orders).orders"/>
  </node>
</launch>
