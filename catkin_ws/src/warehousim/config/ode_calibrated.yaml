# warehousim's parameters for predicting the ODE run, written by `make calibrate` (tools/calibrate.py).
# Measured from 48 lifts and 2.752 s per metre moving in ODE; speed fitted to it (warehousim S1: 2.754 s per metre).
# Every other parameter keeps config/default.yaml's value.
accel: 0.500
yaw_accel: 2.000
turn_threshold: 0.600
bend_angle: 0.150
bend_speed: 0.200
approach_speed: 0.050
lift_up_s: 2.533
lift_down_s: 2.542
load_length: 1.200
load_width: 0.800
speed: 0.436
