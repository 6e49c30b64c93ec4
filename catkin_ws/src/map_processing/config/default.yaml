# map_processing: every parameter with its default (GraphParams).
map_file: ""             # required: the floorplan, a .mif with its .mid beside it
max_room_size_m: 10000.0 # m, largest width or height of the Rooms' bounding box (walls, obstacles, lanes lie inside it)
max_coordinate_m: 1.0e+8 # m, largest |x| or |y| of a Room vertex
vehicle_length: 0.762    # m, Table I
vehicle_width: 0.635     # m, Table I
load_length: 0.0         # m, the load carried centred and along the vehicle (1.2 x 0.8: a EUR pallet); 0 = none
load_width: 0.0          # m; lanes, spacing and holds keep the larger of vehicle and load clear
# How the vehicles move, published with the lanes (WarehouseGraph): the scheduler's timed plans, the planner's time
# costs and warehouse_status's lower bounds all take it from there (warehouse_bringup's config/ode_motion.yaml: ODE's).
vehicle_speed: 0.5       # m/s, cruising
vehicle_yaw_rate: 1.0    # rad/s, turning in place
vehicle_turn_threshold: 0.05 # rad of heading change below which a vehicle drives on instead of turning in place
lift_up_s: 2.0           # s to lift a pallet
lift_down_s: 2.0         # s to lower one
safety_margin: 0.10      # m added to the half-width when growing obstacles
resolution: 0.05         # m per cell of the clearance grid
vehicle_gap: 0.5         # m between queued vehicles, for arc capacity
min_spur_length: 1.0     # m; dead-end skeleton branches shorter than this are pruned
simplify_tolerance: 0.05 # m, Douglas-Peucker tolerance for arc polylines
two_lane_aisles: true    # aisles at least two_lane_min_width wide get two one-way lanes; false: one two-way lane each (the paper's network)
two_lane_min_width: 0.0  # m; 0 = derived: 2 * footprint width + 6 * safety_margin (1.87 m without a load)
open_area_roadmaps: false # true: open areas get a lattice of lanes instead of the skeleton's ring (README)
open_area_clearance: 2.5 # m; a cell within this of a cell this far from every wall is in an open area
roadmap_pitch: 3.0       # m between the lattice's lanes
