# Every truck order mission_planner accepted while running (latched), in the order it accepted them: their missions
# are numbered on from the orders it started with, in this order (mission_planner::appendMissions), so that
# warehouse_status and a simulator's monitor follow the same plan.
Header header
TruckOrder[] orders
uint32[] first_mission   # per order, the id of its first mission
uint32[] missions        # per order, how many missions it added
float64[] accepted_s     # per order, the planner's time (s) when it accepted it: its truck is announced then
