# warehouse_status's view of one vehicle (state codes as VehicleState: IDLE, MOVING, WAITING, LIFTING, FAULT, OFFLINE).
string vehicle
uint8 state
geometry_msgs/Pose2D pose
uint32 last_node
int64 mission_id          # -1: none
bool loaded
int64 pallet_id           # the mission's pallet it carries; -1: none
string pallet_type
uint32[] route_arcs       # the route still ahead
uint32[] granted_arcs     # the part of it the supervisor has granted
float64 distance_m        # driven so far (lane-graph length between reported nodes)
float64 moving_s
float64 waiting_s
float64 idle_s
time last_update          # stamp of its last accepted state
