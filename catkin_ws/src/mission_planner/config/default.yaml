# mission_planner: every parameter with its default.
scenario_dir: ""  # required: one truck order XML file per truck
method: "munkres_sa"  # assignment strategy: munkres, munkres_sa, cyclic, max_demand, greedy
release: "on_group_done"  # when a later loading group may start: on_group_done (paper) or on_pickup
sa_temperature: 5800.0  # simulated annealing start temperature T
sa_cooling: 0.6  # cooling constant alpha, in (0, 1)
sa_iterations: 10  # I_max, >= 0
seed: 1  # random seed, deterministic for a seed
dispatch_busy: false  # also give a busy vehicle without a next mission its next one (true: no trip home between missions)
cost: "distance"  # what a pair costs: distance (the paper's, m) or time (s until delivered, station queues counted)
production_delay_s: 5.0  # s between a pallet taken and the next one, for time costs
max_pallets_per_order: 1000  # most pallets one truck order may ask for: each is a mission to keep and plan; more is an error at its line
fleet_wait_s: 5.0  # at start, s (of ROS time and of wall time alike: vehicles connect at their own pace) to wait for the whole fleet online before dispatching to part of it
accepted_orders_file: ""  # where orders accepted while running are kept for a planner started again mid-run (relative: in the ROS log directory); "": not kept
