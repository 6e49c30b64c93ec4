# Assignments the planner dispatches at one instant.
Header header
string method            # munkres, munkres_sa, cyclic, max_demand, greedy
Assignment[] assignments
