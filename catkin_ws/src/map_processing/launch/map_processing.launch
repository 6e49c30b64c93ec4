<!-- The lane graph of one floorplan, published latched on warehouse_graph, map and lane_markers. -->
<launch>
  <arg name="map" default="$(find map_processing)/../../../maps/vmac2011.mif"/>
  <arg name="load_length" default="0" doc="m, the load carried centred along the vehicle (1.2: a EUR pallet); 0 = none"/>
  <arg name="load_width" default="0" doc="m, across the vehicle (0.8: a EUR pallet); lanes keep the larger of vehicle and load clear"/>
  <node pkg="map_processing" type="map_processing_node" name="map_processing" output="screen" required="true">
    <rosparam command="load" file="$(find map_processing)/config/default.yaml"/>
    <param name="map_file" value="$(arg map)"/>
    <param name="load_length" value="$(arg load_length)"/>
    <param name="load_width" value="$(arg load_width)"/>
  </node>
</launch>
