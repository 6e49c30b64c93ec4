#!/usr/bin/env bash
# tests/des_planner_restart.test with other scenarios, supervisors and instants: RUNS launches (default 12) of
# S1-S3 under tpg and modified_banker through the whole ROS graph and TCP, mission_planner killed (SIGKILL) at
# two instants drawn at random (SEED) between 20 s and 700 s of virtual time and started again. Each must
# deliver every pallet in loading order without an incident and give the figures of the batch run that nothing
# interrupted. Prints each launch and the count that did not; part of `make bench`; never fails on time.
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-12}
RANDOM=${SEED:-1}
fails=0
for ((k = 0; k < runs; k++)); do
  scenario=s$((k % 3 + 1))
  supervisor=$([ $((k / 3 % 2)) -eq 0 ] && echo tpg || echo modified_banker)
  a=$((20 + RANDOM % 340)) b=$((360 + RANDOM % 340))
  log=$(mktemp)
  # The package's tests/ is a link to the repository's: rostest is told the package.
  pkg=$PWD/catkin_ws/src/warehouse_bringup
  ROS_HOME=$PWD/catkin_ws/build/ros_home /usr/bin/python3 /usr/bin/rostest --pkgdir="$pkg" --package=warehouse_bringup \
    "$pkg/tests/des_planner_restart.test" scenario:=$scenario supervisor:=$supervisor "kill_at:=[$a, $b]" \
    > "$log" 2>&1
  if grep -q "RESULT: SUCCESS" "$log"; then
    echo "restart_sweep: $scenario $supervisor kills at $a s, $b s: ok"
  else
    fails=$((fails + 1))
    echo "restart_sweep: $scenario $supervisor kills at $a s, $b s: FAILED"
    grep -E "AssertionError|Error|FAIL" "$log" | head -5
  fi
  rm -f "$log"
done
echo "restart_sweep: runs=$runs failed=$fails"
