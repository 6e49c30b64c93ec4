# The figures of a lifelong run, where truck orders keep arriving (warehouse_model lifelong_metrics.h): steady-state
# throughput and order latency, the first warmup_s left out.
Header header
float64 warmup_s
float64 window_s         # from warmup_s to the time of these figures
float64 throughput_per_h # pallets delivered within the window, per hour of it
float64 latency_mean_s   # order arrival to its last pallet, over the window's orders finished; NaN if none
float64 latency_p95_s    # nearest rank; NaN if none
uint32 orders            # arrived within the window
uint32 orders_open       # of those, not finished yet
float64 utilisation_pct  # of the vehicles' time within the window, the share not idle
bool final               # the run's end (its duration reached), not a live figure
