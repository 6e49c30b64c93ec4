# warehousim: every parameter with its default.
speed: 0.5  # m/s nominal vehicle speed
yaw_rate: 1.0  # rad/s turning in place
lift_up_s: 2.0  # s to lift a pallet
lift_down_s: 2.0  # s to lower a pallet
production_delay_s: 5.0  # a new pallet appears this long after the last is taken
deadlock_timeout_s: 120.0  # virtual s with missions pending and nobody moving
seed: 1  # random seed
step_s: 0.05  # fixed virtual time step
vehicle_length: 0.762  # m, Table I: footprint for the collision monitor
vehicle_width: 0.635  # m, Table I
load_length: 0.0  # m, the load carried centred and along the vehicle (1.2 x 0.8: a EUR pallet); 0 = none
load_width: 0.0  # m; a loaded vehicle's footprint is the larger of vehicle and load
following_gap: 0.3  # m a vehicle keeps to the one ahead (its bumper sensor)
turn_threshold: 0.05  # rad of heading error above which it turns in place
accel: 0.0  # m/s^2 to speed up and to brake for a stop (0: at once)
yaw_accel: 0.0  # rad/s^2 to start and stop a turn in place (0: at once)
bend_angle: 0.0  # rad: bends sharper than this (up to turn_threshold) are driven at bend_speed
bend_speed: 0.0  # m/s at the corner of such a bend (0: no slowing)
approach_speed: 0.05  # m/s, the least speed while braking for a stop (with accel > 0)
faults: ""  # vehicles that drive slower or stop a while: "agv_2:slow=0.5,agv_3:pause=150+100"
