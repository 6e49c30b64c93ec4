# What the scheduler knows of one vehicle.
uint8 IDLE=0       # at its dock, no mission
uint8 MOVING=1
uint8 WAITING=2    # stopped by the supervisor
uint8 LIFTING=3
uint8 FAULT=4       # broken down for good (a FAULT, silence past breakdown_timeout_s, or trapped): no more work
uint8 OFFLINE=5    # GoTo session lost; holds its resources where it stopped

Header header
string vehicle
uint8 state
geometry_msgs/Pose2D pose
uint32 last_node
int64 mission_id          # -1: none
int64 next_mission_id     # the mission it takes up after this one, -1: none
bool loaded
string pallet_type
uint32[] route_arcs       # the route still ahead
uint32[] granted_arcs     # the part of it the supervisor has granted
float64 distance_m        # driven so far
float64 moving_s          # time moving so far
float64 waiting_s         # time waiting on the supervisor so far
float64 idle_s            # time idle at the dock so far
uint64 reports            # reports (ARRIVED, LIFTED) the scheduler has taken in from this vehicle
uint64 commands           # GoTo commands (GOTO, LIFT) it has numbered for this vehicle in the current session
string fault              # FAULT: why it was retired
uint32[] blocked_nodes     # FAULT: the lane nodes of what it holds, which nobody can pass any more
uint32[] blocked_arcs      # FAULT: the lane arcs of what it holds
