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
# The same S1 through the whole ROS graph and the GoTo TCP interface: its wall time.
echo "== warehouse_bringup/warehouse.launch sim:=des scenario:=s1 (full ROS graph, TCP)"
start=$(date +%s.%N)
line=$(ROS_HOME=$PWD/catkin_ws/build/ros_home roslaunch --screen warehouse_bringup warehouse.launch port:=7399 2>&1 \
  | grep -E "^distance_m=" | head -1)
echo "tcp_run_wall_s=$(echo "$(date +%s.%N) - $start" | bc) $line"
