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
# How the vehicles move (map_processing's parameters of the same names), as the scheduler's timed plans, the
# planner's time costs and the lower bounds assume it.
float64 vehicle_speed           # m/s, cruising
float64 vehicle_yaw_rate        # rad/s, turning in place
float64 vehicle_turn_threshold  # rad of heading change below which a vehicle drives on instead of turning in place
float64 lift_up_s               # s to lift a pallet
float64 lift_down_s             # s to lower one
