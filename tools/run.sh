#!/usr/bin/env bash
# `make run`: the warehouse system on the bundled default map and scenario, headless.
# Until the simulators exist it runs the parts that do and says plainly what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
map=${MAP:-maps/vmac2011.mif}
scenario=${SCENARIO:-orders/s1}

echo "make run: map=$map scenario=$scenario"
ran=0
if [ -f "$map" ] && command -v rosrun >/dev/null && rospack find map_processing >/dev/null 2>&1 \
   && [ -x catkin_ws/devel/lib/map_processing/map_tool ]; then
  echo "map_processing (lane graph of the map):"
  rosrun map_processing map_tool "$map"
  ran=1
fi
if [ -d "$scenario" ] && [ -x catkin_ws/devel/lib/mission_planner/order_tool ]; then
  echo "mission_planner (loading groups of $scenario):"
  rosrun mission_planner order_tool --map "$map" "$scenario"
fi
cat <<MSG
Not yet there: task_scheduler (issue 5), warehousim (issue 6),
ode_simulator (issue 7), agv_controller and goto_bridge (issue 8), warehouse_status (issue 9).
The full system run (roslaunch warehouse_bringup warehouse.launch) arrives with the simulators.
MSG
[ $ran -eq 1 ] || echo "Nothing of the system runs yet: only the workspace, its messages and parameter checks build and test."
