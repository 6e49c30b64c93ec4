# warehouse_status: every parameter with its default.
progress_period_s: 10.0  # s of wall time between headless progress lines
report_dir: ""  # where the final YAML and Markdown report go; empty: none
