#!/usr/bin/env bash
# `make run`: the whole warehouse system on the bundled default map and scenario, headless, to
# completion, printing the metrics row and the wall time. Defaults: the ODE physics world, S1 on
# vmac2011. Override with SIM=des (warehousim, seconds instead of minutes), MAP=..., SCENARIO=s2.
set -eo pipefail
cd "$(dirname "$0")/.."
map=${MAP:-$PWD/maps/vmac2011.mif}
scenario=${SCENARIO:-s1}
sim=${SIM:-ode}
export ROS_HOME=${ROS_HOME:-$PWD/catkin_ws/build/ros_home}
echo "make run: sim=$sim map=$map scenario=$scenario"
log=$(mktemp)
status=0
start=$(date +%s)
roslaunch --screen warehouse_bringup warehouse.launch sim:="$sim" map:="$map" scenario:="$scenario" > "$log" 2>&1 || status=$?
# des: warehousim's row (its independent monitor); ode: warehouse_status's (ODE contacts counted).
grep -E "^(warehouse_status: )?(distance_m=|Truck-)|warehousim: (every|deadlock|time limit)|ode_simulator: collision|ERROR|FATAL" "$log" |
  sed 's/\x1b\[[0-9;]*m//g' || true
grep -oE "ode_simulator: closest approach .*\)" "$log" | tail -1 || true
grep -qE "^(warehouse_status: )?distance_m=" "$log" || { echo "make run: the run did not finish; full log: $log"; exit 1; }
wall=$(( $(date +%s) - start ))
sim_s=$(grep -oE "^(warehouse_status: )?distance_m=.* time_s=[0-9.]+" "$log" | tail -1 | grep -oE "[0-9.]+$")
echo "make run: ${wall} s wall, ${sim_s} s simulated: $(awk -v s="$sim_s" -v w="$wall" 'BEGIN { printf "%.1f", (w > 0 ? s / w : 0) }')x real time held, start-up included"
rm -f "$log"
exit $status
