# ode_simulator: every parameter with its default.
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
