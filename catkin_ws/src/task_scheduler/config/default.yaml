# task_scheduler: every parameter with its default.
supervisor: "modified_banker"  # safety test: banker, modified_banker or lookahead
k_routes: 5  # alternative routes tried (k shortest), >= 1
address: "127.0.0.1"  # GoTo server address (loopback by default)
port: 7373  # GoTo server TCP port, 1..65535; 0: a free one the OS picks, published as ~bound_port
heartbeat_timeout_s: 3.0  # a vehicle silent this long is treated as stopped
max_line_bytes: 4096  # longest GoTo message accepted
report_time_tolerance_s: 600.0  # s a report's time= may be off the node's ROS time (and never before the vehicle's last); else ERROR
