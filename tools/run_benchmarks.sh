#!/usr/bin/env bash
# `make bench`: runs every benchmark program of the packages (devel/lib/<pkg>/*_bench) and prints
# their figures. Benchmarks never fail on time.
set -uo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
found=0
for bench in catkin_ws/devel/lib/*/*_bench; do
  [ -x "$bench" ] || continue
  found=1
  echo "== $(basename "$(dirname "$bench")")/$(basename "$bench")"
  (cd "$(pwd)" && "$bench") || echo "   (exited with status $?)"
done
[ $found -eq 1 ] || echo "no benchmark programs built yet"
echo "== tools/fault_sweep.sh (slow, paused, cut-off and broken-down vehicles with every supervisor)"
tools/fault_sweep.sh
echo "== tools/restart_sweep.sh (mission_planner killed twice mid-run, S1-S3, tpg and modified_banker)"
tools/restart_sweep.sh
echo "== tools/restart_sweep.sh NODE=scheduler (task_scheduler killed twice mid-run, replayed from its journal)"
NODE=scheduler tools/restart_sweep.sh
echo "== tools/compare_options.sh: idle vehicles only against busy ones too (120 generated halls and S1-S3)"
tools/compare_options.sh idle_only "--dispatch-busy 0" busy_too "--dispatch-busy 1"
echo "== tools/web_bench.py (the operator's page with 200 vehicles on maps/xl: frames rendered, server CPU)"
/usr/bin/python3 tools/web_bench.py || echo "   (exited with status $?)"
# The same S1 through the whole ROS graph and the GoTo TCP interface: its wall time, on a master of
# its own (port 0 for GoTo), so it collides with nothing else on the host.
echo "== warehouse_bringup/warehouse.launch sim:=des scenario:=s1 (full ROS graph, TCP)"
master=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
start=$(date +%s.%N)
line=$(ROS_HOME=$PWD/catkin_ws/build/ros_home ROS_MASTER_URI=http://127.0.0.1:$master \
  roslaunch -p "$master" --screen warehouse_bringup warehouse.launch sim:=des scenario:=s1 2>&1 \
  | grep -E "^distance_m=" | head -1)
echo "tcp_run_wall_s=$(echo "$(date +%s.%N) - $start" | bc) $line"
# Whether the TCP run is always the batch run: DES_REPEAT_RUNS launches, idle and under load.
runs=${DES_REPEAT_RUNS:-20}
echo "== tools/des_repeat.sh $runs (DES S1 through TCP against the batch run)"
tools/des_repeat.sh "$runs" | grep -v ": match ("
echo "== tools/des_repeat.sh $runs --load"
tools/des_repeat.sh "$runs" --load | grep -v ": match ("
