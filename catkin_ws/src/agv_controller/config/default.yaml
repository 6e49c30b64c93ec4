# agv_controller: every parameter with its default.
max_speed: 0.5  # m/s
max_accel: 0.5  # m/s^2
max_yaw_rate: 1.0  # rad/s
turn_in_place_angle: 0.6  # rad of heading error above which the vehicle turns in place
lookahead: 0.4  # m, pure-pursuit look-ahead distance
position_tolerance: 0.03  # m, station stop
heading_tolerance: 0.05  # rad, station stop
