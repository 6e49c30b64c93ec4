# warehouse_status: every parameter with its default.
progress_period_s: 10.0  # s of wall time between headless progress lines
report_dir: ""  # where the final YAML and Markdown report go; empty: none
publish_period_s: 0.5  # s of wall time between status, metrics and marker messages
production_delay_s: 5.0  # s a station takes to put out its next pallet, for the lower bounds (the vehicles' motion comes with the lane graph)
deadlock_timeout_s: 120.0  # simulated s with missions left and no progress reported: a deadlock
