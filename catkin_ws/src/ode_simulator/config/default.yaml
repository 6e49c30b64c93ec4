# ode_simulator: every parameter with its default (the node also takes map, vehicles, max_time_s).
step_s: 0.005  # fixed physics step
real_time_factor: 0.0  # 1 = wall-clock pace, 0 = as fast as possible
chassis_mass_kg: 150.0  # Table I
wheel_radius_m: 0.1  # Table I
max_wheel_speed: 20.0  # rad/s, Table I
wheel_torque_nm: 40.0  # motor torque limit
pallet_mass_kg: 50.0  # mass of a loaded pallet
production_delay_s: 5.0  # a new pallet appears this long after the last is taken
laser: true  # simulate laser scans
pose_fix_rate_hz: 2.0  # absolute pose fix rate
pose_fix_noise_m: 0.02  # pose fix standard deviation
chassis_length_m: 0.762  # Table I
chassis_width_m: 0.635  # Table I
chassis_height_m: 0.406  # Table I
wheel_track_m: 0.46  # distance between the two driven wheels
wheel_friction: 0.9  # wheel-floor Coulomb friction
lift_time_s: 2.0  # a lift raises or lowers in this time
lift_tolerance_m: 0.25  # a lift attaches a pallet whose centre is this close
truck_tolerance_m: 0.5  # a pallet is handed over this close to a truck
pallet_length_m: 1.2  # along the vehicle (a EUR pallet; give map_processing the same load_length)
pallet_width_m: 0.8  # across the vehicle (load_width)
wall_height_m: 2.0  # walls and obstacles are extruded to this height
laser_beams: 91  # rays per scan
laser_fov_rad: 4.71238898  # 270 degrees
laser_range_m: 8.0
laser_rate_hz: 10.0  # scans per simulated second
pose_fix_noise_rad: 0.01  # pose fix heading standard deviation
odom_rate_hz: 50.0  # odometry, tf and ground truth
cmd_vel_timeout_s: 0.5  # stop without cmd_vel for this long (simulated time)
seed: 1  # pose fix noise
solver_iterations: 20  # dWorldQuickStep iterations (10: faster, wheels creep more)
