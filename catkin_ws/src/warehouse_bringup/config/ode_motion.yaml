# How the ODE vehicles move, as `make calibrate` (tools/calibrate.py) measured it: map_processing publishes it with
# the lane graph, and the scheduler's timed plans (tpg), the planner's time costs and warehouse_status's lower bounds
# take it from there instead of the nominal 0.5 m/s and 2 s lifts (control.launch's motion_file; warehouse.launch
# gives it with sim:=ode). Every vehicle of a real fleet would have its own measured.
map_processing:
  vehicle_speed: 0.436  # m/s: the cruise speed at which warehousim moves as many seconds per metre as ODE
  vehicle_turn_threshold: 0.6  # rad: the controller drives through bends up to this
  lift_up_s: 2.533  # s, lifting as the scheduler sees it (GoTo round trips included)
  lift_down_s: 2.542  # s, lowering
