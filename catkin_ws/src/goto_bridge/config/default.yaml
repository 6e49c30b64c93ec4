# goto_bridge: every parameter with its default.
vehicle_id: ""  # required (the node defaults it to its namespace): the id the scheduler knows this vehicle by
host: "127.0.0.1"  # scheduler address
port: 7373  # scheduler GoTo port; 0: read from port_param once the scheduler has set it
port_param: "/task_scheduler/bound_port"  # with port 0: where the scheduler publishes the port it bound
key_file: ""  # this vehicle's own GoTo key file (goto_protocol's goto_key derive): what a real robot holds
fleet_key_file: ""  # or the fleet key file (the vehicle's key is derived from it); exactly one of the two
heartbeat_period_s: 1.0  # s between heartbeats
heartbeat_timeout_s: 3.0  # the link is lost after this long with nothing received
reconnect_min_s: 0.5  # first reconnect back-off
reconnect_max_s: 8.0  # largest reconnect back-off
pose_period_s: 0.5  # POSE reports while connected
arrive_margin_m: 0.02  # a GOTO followed by more is ARRIVED this close to its end
poll_rate_hz: 20.0  # the node's loop (network, vehicle status)
