# warehousim: every parameter with its default.
speed: 0.5  # m/s nominal vehicle speed
yaw_rate: 1.0  # rad/s turning in place
lift_up_s: 2.0  # s to lift a pallet
lift_down_s: 2.0  # s to lower a pallet
production_delay_s: 5.0  # a new pallet appears this long after the last is taken
deadlock_timeout_s: 120.0  # virtual s with missions pending and nobody moving
seed: 1  # random seed
