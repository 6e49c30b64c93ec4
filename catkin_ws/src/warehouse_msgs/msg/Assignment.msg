# The planner's decision for one vehicle (a pair of the decision function X_t).
string vehicle
Mission mission
float64 cost             # m, shortest distance over input to output
