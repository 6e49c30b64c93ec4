#!/usr/bin/env bash
# Runs every check, unit test and rostest of the workspace; ends with "N passed, N failed".
set -o pipefail
cd "$(dirname "$0")/.."
ws=catkin_ws
results=$ws/build/test_results
# shellcheck disable=SC1091
source $ws/devel/setup.bash
set -u

checks=()
if tools/lint.sh; then checks+=("lint=pass"); else checks+=("lint=fail"); fi
# That the layering check does fail on a ROS include in a ROS-free library (and passes on this workspace).
if /usr/bin/python3 tools/check_layering_test.py; then checks+=("layering_test=pass"); else checks+=("layering_test=fail"); fi
# Each package README's ROS API table is what its node's code and config yaml say (tools/ros_api.py rewrites them).
if /usr/bin/python3 tools/ros_api.py --check; then checks+=("ros_api=pass"); else checks+=("ros_api=fail"); fi
# A short run of each fuzzer on its committed corpus (about 2-3 min with the build): a crash,
# sanitizer report, hang or uncaught exception fails it. `make fuzz` runs them longer.
if FUZZ_SECONDS=${FUZZ_SECONDS:-30} tools/fuzz.sh run; then checks+=("fuzz=pass"); else checks+=("fuzz=fail"); fi

rm -rf "$results"
status=pass
(cd $ws && catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$(nproc)" tests) || status=fail
checks+=("build_tests=$status")
# One test at a time: rostests start their own masters and scenario runs want both cores.
(cd $ws && catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j1 run_tests) || true
tools/test_summary.py "$results" "${checks[@]}"
