# The paper's Table III figures for one run, live or final.
Header header
float64 distance_m       # total metres driven by all vehicles
float64 time_s           # start to the last pallet delivered (so far)
uint32 pallets           # delivered
uint32 pallets_ordered
uint32 pallets_undeliverable  # reported with a reason (the planner's mission_status), e.g. cut off by a breakdown
float64 idle_pct         # mean share of time a vehicle is idle at its dock
float64 waiting_pct      # mean share of time a vehicle is stopped by the supervisor
uint32 deadlocks
uint32 collisions
uint32 order_violations
float64 lb_s             # lower bound on time_s
float64 lb_tight_s       # a lower bound a schedule can approach (warehouse_model lower_bound.h)
bool complete
string[] loading         # per truck, its loading sequence grouped by stop, as in Table II ("Truck-2: BA-CCA-A")
