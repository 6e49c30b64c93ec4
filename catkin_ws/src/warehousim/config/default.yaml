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
following_gap: 0.3  # m a vehicle keeps to the one ahead (its bumper sensor)
turn_threshold: 0.05  # rad of heading error above which it turns in place
faults: ""  # vehicles that drive slower or stop a while: "agv_2:slow=0.5,agv_3:pause=150+100"
