#!/usr/bin/env bash
# Builds the gtest binaries with -fsanitize=address,undefined in catkin_ws/build_sanitize (its own
# build and devel spaces: catkin_ws/build and catkin_ws/devel are not touched) and runs them.
#   tools/sanitize.sh [TARGET...]   default: the unit tests of the ROS-free cores
# Prints per binary the tests passed/failed and the sanitizer reports; fails on either. Long: the
# exhaustive verifications of task_scheduler_test take tens of minutes under ASan on 2 cores.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ws=$PWD/catkin_ws
out=$ws/build_sanitize
JOBS=${JOBS:-2}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(map_processing_test mission_planner_test task_scheduler_test goto_protocol_test warehouse_web_test)
fi
# -O1 keeps the tests' run time sane under ASan; frame pointers give readable stacks.
# UBSan keeps going after a report (GCC's default) so that one run lists them all.
# -Wno-maybe-uninitialized: GCC 12 at -O1 with ASan warns falsely inside libstdc++ (std::regex), and -Werror stops it.
san="-fsanitize=address,undefined -fno-omit-frame-pointer"
mkdir -p "$out/results"
(cd "$ws" && nice catkin_make --source src --build "$out" -DCATKIN_DEVEL_PREFIX="$out/devel" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g $san -Wno-maybe-uninitialized" \
  -DCMAKE_C_FLAGS_SANITIZE="-O1 -g $san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san" \
  -j"$JOBS" "${targets[@]}") >"$out/build.log" 2>&1 || { tail -30 "$out/build.log"; echo "sanitize: build failed, see $out/build.log"; exit 1; }

status=0
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1
for target in "${targets[@]}"; do
  binary=$(find "$out/devel/lib" -name "$target" -type f -perm -u+x | head -1)
  log=$out/results/$target.log
  start=$(date +%s)
  nice "$binary" --gtest_output=xml:"$out/results/$target.xml" >"$log" 2>&1
  rc=$?
  reports=$(grep -cE 'runtime error:|ERROR: (Address|Leak)Sanitizer' "$log")
  summary=$(grep -E '^\[  (PASSED|FAILED)  \]' "$log" | tr '\n' ' ')
  echo "sanitize: $target: exit $rc, $reports sanitizer reports, $(($(date +%s) - start)) s; $summary"
  if [ "$rc" -ne 0 ] || [ "$reports" -ne 0 ]; then
    grep -E -A3 'runtime error:|ERROR: (Address|Leak)Sanitizer' "$log" | head -20
    status=1
  fi
done
exit $status
