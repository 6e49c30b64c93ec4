#!/usr/bin/env bash
# tests/des_planner_restart.test (NODE=planner, the default) or tests/des_scheduler_restart.test
# (NODE=scheduler) with other scenarios, supervisors and instants: RUNS launches (default 12) of S1-S3 under tpg
# and modified_banker through the whole ROS graph and TCP, the node killed (SIGKILL) at two instants drawn at
# random (SEED) between 20 s and 700 s of virtual time and started again. Each must deliver every pallet in
# loading order without an incident (the planner's test also asserts the figures of the batch run that nothing
# interrupted). For the scheduler it also prints whether the run still took the batch run's time and distance
# (a report in flight when it died makes its vehicle do that command again). Prints each launch and the count
# that failed; part of `make bench`; never fails on time.
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-12}
node=${NODE:-planner}
RANDOM=${SEED:-1}
fails=0 same=0
[ "$node" = planner ] || [ "$node" = scheduler ] || { echo "restart_sweep: NODE must be planner or scheduler" >&2; exit 2; }
for ((k = 0; k < runs; k++)); do
  scenario=s$((k % 3 + 1))
  supervisor=$([ $((k / 3 % 2)) -eq 0 ] && echo tpg || echo modified_banker)
  a=$((20 + RANDOM % 340)) b=$((360 + RANDOM % 340))
  log=$(mktemp)
  # The package's tests/ is a link to the repository's: rostest is told the package.
  pkg=$PWD/catkin_ws/src/warehouse_bringup
  ROS_HOME=$PWD/catkin_ws/build/ros_home /usr/bin/python3 /usr/bin/rostest --pkgdir="$pkg" --package=warehouse_bringup \
    "$pkg/tests/des_${node}_restart.test" scenario:=$scenario supervisor:=$supervisor "kill_at:=[$a, $b]" \
    > "$log" 2>&1
  figures=""
  if [ "$node" = scheduler ]; then
    ros=$(grep -a -o -m1 "^distance_m=[0-9.]* time_s=[0-9.]*" "$log")
    batch=$(catkin_ws/devel/lib/warehousim/warehousim --map maps/vmac2011.mif --orders orders/$scenario --seed 1 \
      --supervisor $supervisor 2>/dev/null | grep -a -o -m1 "^distance_m=[0-9.]* time_s=[0-9.]*")
    if [ -n "$ros" ] && [ "$ros" = "$batch" ]; then
      same=$((same + 1))
      figures=" (the batch run's: $ros)"
    else
      figures=" ($ros; batch: $batch)"
    fi
  fi
  if grep -q "RESULT: SUCCESS" "$log"; then
    echo "restart_sweep: $node $scenario $supervisor kills at $a s, $b s: ok$figures"
  else
    fails=$((fails + 1))
    echo "restart_sweep: $node $scenario $supervisor kills at $a s, $b s: FAILED$figures"
    grep -E "AssertionError|Error|FAIL" "$log" | head -5
  fi
  rm -f "$log"
done
echo "restart_sweep: node=$node runs=$runs failed=$fails$([ "$node" = scheduler ] && echo " same_as_batch=$same")"
