#!/usr/bin/env bash
# catkin_lint over every package (errors and warnings both fail), the layering (no ROS in a ROS-free library:
# tools/check_layering.py, its libraries' links too once built) and clang-format conformance.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0
catkin_lint -W2 --strict catkin_ws/src || status=1
libs=()
if [ -d catkin_ws/devel/lib ]; then libs=(--libs catkin_ws/devel/lib); fi
/usr/bin/python3 tools/check_layering.py catkin_ws/src "${libs[@]}" || status=1
mapfile -t sources < <(find catkin_ws/src \( -name '*.cpp' -o -name '*.h' \) | sort)
if [ ${#sources[@]} -gt 0 ]; then
  clang-format --dry-run --Werror "${sources[@]}" || { echo "lint: run 'make format'"; status=1; }
fi
exit $status
