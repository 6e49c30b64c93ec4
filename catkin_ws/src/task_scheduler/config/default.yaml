# task_scheduler: every parameter with its default.
supervisor: "tpg"  # tpg (plans in time, a temporal plan graph), or a safety test: banker, modified_banker, lookahead
tpg_headway_s: 2.0  # tpg: predicted gap behind the vehicle ahead on an arc, s
tpg_slack_s: 3.0  # tpg: how long a new plan may keep a planned visit waiting, s
tpg_orders: 6  # tpg: priority orders a joint re-plan tries, >= 1
tpg_plans_max: 72  # tpg: most vehicle plans a joint re-plan makes over its orders; a larger one tries fewer orders (0: no bound)
tpg_retry_s: 1.0  # tpg: where a joint re-plan takes more than tpg_retry_above vehicles, a route that could not be planned is tried again this much later or at the next pick or delivery, s
tpg_retry_above: 12  # tpg: the size of a joint re-plan above which tpg_retry_s applies (0: always)
tpg_rest_at_work: true  # tpg: stay where the last work was (a dead-end station or truck) instead of going back to the dock
k_routes: 5  # alternative routes tried (k shortest), >= 1
address: "127.0.0.1"  # GoTo server address (loopback by default)
port: 7373  # GoTo server TCP port, 1..65535; 0: a free one the OS picks, published as ~bound_port
heartbeat_timeout_s: 3.0  # a vehicle silent this long is treated as stopped
max_line_bytes: 4096  # longest GoTo message accepted
max_connections: 1024  # GoTo connections at once (a fleet of hundreds); more are refused
breakdown_timeout_s: 120.0  # a vehicle offline this long is taken as broken down for good (retired); 0: never
trapped_timeout_s: 90.0  # with vehicles broken down, no progress this long retires one stuck vehicle; 0: never
report_time_tolerance_s: 600.0  # s a report's time= may be off the node's ROS time (and never before the vehicle's last); else ERROR
