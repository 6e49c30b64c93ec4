#!/usr/bin/env bash
# `make run`: the whole warehouse system on the bundled default map and scenario, headless, to
# completion, printing the metrics row. Override with MAP=..., SCENARIO=s2, SIM=des.
set -eo pipefail
cd "$(dirname "$0")/.."
map=${MAP:-$PWD/maps/vmac2011.mif}
scenario=${SCENARIO:-s1}
sim=${SIM:-des}
export ROS_HOME=${ROS_HOME:-$PWD/catkin_ws/build/ros_home}
echo "make run: sim=$sim map=$map scenario=$scenario"
echo "(the ODE physics world, sim:=ode, is not there yet: issues 7 and 8; sim:=des is warehousim over the GoTo TCP interface)"
log=$(mktemp)
status=0
roslaunch --screen warehouse_bringup warehouse.launch sim:="$sim" map:="$map" scenario:="$scenario" > "$log" 2>&1 || status=$?
grep -E "^(distance_m=|Truck-)|warehousim: (every|deadlock|time limit)|ERROR|FATAL" "$log" | sed 's/\x1b\[[0-9;]*m//g' || true
grep -q "^distance_m=" "$log" || { echo "make run: the run did not finish; full log: $log"; exit 1; }
rm -f "$log"
exit $status
