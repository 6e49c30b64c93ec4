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
grep -qE "^(warehouse_status: )?distance_m=" "$log" || { echo "make run: the run did not finish; full log: $log"; exit 1; }
echo "make run: $(( $(date +%s) - start )) s wall"
rm -f "$log"
exit $status
