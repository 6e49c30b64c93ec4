# warehouse_status: every parameter with its default.
progress_period_s: 10.0  # s of wall time between headless progress lines
report_dir: ""  # where the final YAML and Markdown report go; empty: none
publish_period_s: 0.5  # s of wall time between status, metrics and marker messages
# the vehicles' nominal figures for the lower bounds lb_s and lb_tight_s (warehouse_model's TimingModel defaults)
speed: 0.5  # m/s
yaw_rate: 1.0  # rad/s, turning in place
lift_up_s: 2.0  # s
lift_down_s: 2.0  # s
production_delay_s: 5.0  # s
deadlock_timeout_s: 120.0  # simulated s with missions left and no progress reported: a deadlock
