# The scheduler's view of the fleet, stamped with the scheduler's time.
Header header
VehicleState[] vehicles
# Lock-step with the planner (a simulator holds its virtual time until the two agree):
uint64 revision          # bumped whenever something the planner must see changes (events, missions, links)
uint64 pallet_events     # pallet events the scheduler has published so far (their seq runs 1..this)
uint64 answered          # the highest revision the planner has answered (assignments and mission_status)
