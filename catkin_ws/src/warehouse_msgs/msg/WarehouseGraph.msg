# The lane graph map_processing generates from the floorplan (latched).
Header header        # frame_id: map
string map_name
GraphNode[] nodes    # nodes[i].id == i
GraphArc[] arcs      # arcs[j].id == j
