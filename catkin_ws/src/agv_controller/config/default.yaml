# agv_controller: every parameter with its default.
# Path following
max_speed: 0.5  # m/s
max_accel: 0.5  # m/s^2
max_yaw_rate: 1.0  # rad/s
max_yaw_accel: 2.0  # rad/s^2, turning in place
max_lateral_accel: 0.25  # m/s^2: speed on curves is sqrt(this / curvature)
turn_in_place_angle: 0.6  # rad of heading error above which the vehicle turns in place
lookahead: 0.4  # m, pure-pursuit look-ahead distance
bend_radius: 0.2  # m, bends of more than 0.15 rad driven through are turned on about this radius at their corner
approach_speed: 0.05  # m/s, the least speed while closing in on a stop
min_yaw_rate: 0.05  # rad/s, the least turn rate while aligning
# Stopping
position_tolerance: 0.03  # m, station stop (precise)
heading_tolerance: 0.05  # rad, station stop and final heading
coarse_position_tolerance: 0.15  # m, end of a path that is not a station
max_reposition_attempts: 3  # corrections after a station stop missed the tolerance
# Localisation (EKF)
odom_trans_noise: 0.001  # m^2 of position variance added per metre driven
odom_rot_noise: 0.002  # rad^2 of yaw variance added per radian turned
odom_rot_per_m_noise: 0.001  # rad^2 of yaw variance added per metre driven
min_fix_sigma: 0.005  # m and rad: fixes claiming less are taken as this
fix_gate: 16.27  # squared Mahalanobis distance beyond which a fix is an outlier (3 dof, p = 0.001); 0: none
fix_gate_max_rejects: 10  # outliers in a row after which the next fix re-localises
fix_agree_count: 3  # outliers in a row that agree with each other re-localise; 0: off
fix_doubt_hold: 2  # outliers in a row that stop a path being followed until one fuses; 0: off
unknown_fix_sigma: 0.05  # m and rad: for fixes whose covariance says 0 (unknown)
# Watchdogs and the node
odom_timeout_s: 0.5  # no odometry for this long: a path being followed fails ("lost")
fix_timeout_s: 10.0  # no pose fix for this long: a path being followed fails ("lost")
lift_timeout_s: 30.0  # a lift command unanswered for this long fails
control_rate_hz: 30.0  # control loop (ROS time)
map_frame: "map"  # the frame of paths, pose fixes and the tf parent of odom
map_topic: "/map"  # the occupancy grid move_base plans its goals on (map_processing's)
move_base_cushion_m: 0.15  # m move_base's paths keep beyond the map's margin where there is room
