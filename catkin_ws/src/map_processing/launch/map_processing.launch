<!-- The lane graph of one floorplan, published latched on warehouse_graph, map and lane_markers. -->
<launch>
  <arg name="map" default="$(find map_processing)/../../../maps/vmac2011.mif"/>
  <node pkg="map_processing" type="map_processing_node" name="map_processing" output="screen" required="true">
    <rosparam command="load" file="$(find map_processing)/config/default.yaml"/>
    <param name="map_file" value="$(arg map)"/>
  </node>
</launch>
