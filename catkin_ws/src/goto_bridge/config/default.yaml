# goto_bridge: every parameter with its default.
vehicle_id: ""  # required: the id the scheduler knows this vehicle by
host: "127.0.0.1"  # scheduler address
port: 7373  # scheduler GoTo port
heartbeat_period_s: 1.0  # s between heartbeats
reconnect_min_s: 0.5  # first reconnect back-off
reconnect_max_s: 8.0  # largest reconnect back-off
