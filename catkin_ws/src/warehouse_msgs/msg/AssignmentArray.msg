# Assignments the planner dispatches at one instant.
Header header
string method            # munkres, munkres_sa, cyclic, max_demand, greedy
Assignment[] assignments # may be empty: the planner's answer was "nothing to dispatch"
uint64 answers           # the vehicle_states revision this answers (0: not an answer)
