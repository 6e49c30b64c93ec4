# The planner's decision for one vehicle (a pair of the decision function X_t).
string vehicle
Mission mission
float64 cost             # what the pair cost the planner (m, or s with time costs)
bool deliverable         # the truck may take the pallet now (loading order), as mission_status will say
