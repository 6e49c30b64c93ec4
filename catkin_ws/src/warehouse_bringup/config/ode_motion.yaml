# How the ODE vehicles move, as `make calibrate` (tools/calibrate.py) measured it: the scheduler's timed plans
# (tpg) and the planner's time costs use it instead of the nominal 0.5 m/s and 2 s lifts (control.launch's
# motion_file; warehouse.launch gives it with sim:=ode). Every vehicle of a real fleet would have its own measured.
task_scheduler:
  motion_speed: 0.417  # m/s: the cruise speed at which warehousim moves as many seconds per metre as ODE
  motion_turn_threshold: 0.6  # rad: the controller drives through bends up to this
  motion_lift_s: 2.993  # s, lifting and lowering as the scheduler sees them
mission_planner:
  speed: 0.417
  lift_s: 2.993
