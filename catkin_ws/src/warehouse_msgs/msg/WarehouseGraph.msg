# The lane graph map_processing generates from the floorplan (latched).
Header header        # frame_id: map
string map_name
GraphNode[] nodes    # nodes[i].id == i
GraphArc[] arcs      # arcs[j].id == j
# The footprint the lanes were built for (m): the vehicle, and the load it carries centred with its length
# along the vehicle's (0 = none). Lanes, spacing and holds keep the larger of the two clear.
float64 vehicle_length
float64 vehicle_width
float64 load_length
float64 load_width
