#!/usr/bin/env bash
# libFuzzer harnesses of the ROS-free cores, built outside catkin (clang++, ASan + UBSan).
#   tools/fuzz.sh build          compile the fuzzers into catkin_ws/build_fuzz/
#   tools/fuzz.sh run [NAME...]  run each for FUZZ_SECONDS (default 300); fails on a crash, a leak or a hang
#   tools/fuzz.sh merge [NAME...] minimise what the runs found into the committed corpus (-merge=1)
# FUZZ_SECONDS, JOBS (2) and FUZZ_BUILD_DIR (catkin_ws/build_fuzz) may be set in the environment.
# Names: mif order goto_codec goto_session web_request. Each corpus lives in <package>/fuzz/corpus/<name>/.
# Runs write new inputs to catkin_ws/build_fuzz/corpus/<name>/ only: the committed corpus changes
# by `merge`, deliberately. Crash inputs land in catkin_ws/build_fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
src=catkin_ws/src
out=${FUZZ_BUILD_DIR:-catkin_ws/build_fuzz}  # another directory for a build from scratch
CXX=${CXX:-clang++}
JOBS=${JOBS:-2}
FUZZ_SECONDS=${FUZZ_SECONDS:-300}
# Leaks fail too; UBSan reports abort (no recovery) so they count as crashes.
SAN=(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
CXXFLAGS=(-std=c++17 -O1 -g -Wall -Wextra "${SAN[@]}")
all=(mif order goto_codec goto_session web_request)

package_of() {
  case $1 in
    mif) echo map_processing ;;
    order) echo mission_planner ;;
    goto_codec | goto_session) echo goto_protocol ;;
    web_request) echo warehouse_web ;;
    *) echo "fuzz.sh: unknown fuzzer '$1'" >&2; exit 2 ;;
  esac
}

# The sources of map_processing_core, as its CMakeLists.txt lists them (one place to keep).
core_sources() {
  sed -n '/^add_library(${PROJECT_NAME}_core/,/)/p' "$src/$1/CMakeLists.txt" | grep -o 'src/[a-z_]*\.cpp' |
    sed "s|^|$src/$1/|"
}

sources_of() {
  case $1 in
    mif) core_sources map_processing ;;
    order) echo "$src/mission_planner/src/truck_order.cpp" ;;
    # Only the codec and the session: the rest of goto_protocol is Boost.Asio transport.
    goto_codec) printf '%s\n' "$src/goto_protocol/src/auth.cpp" "$src/goto_protocol/src/message.cpp" ;;
    goto_session)
      printf '%s\n' "$src/goto_protocol/src/auth.cpp" "$src/goto_protocol/src/message.cpp" \
        "$src/goto_protocol/src/session.cpp"
      ;;
    # The routes and the percent-decoding they take from goto_protocol; the sockets are Beast's.
    web_request)
      printf '%s\n' "$src/warehouse_web/src/http_routes.cpp" "$src/goto_protocol/src/auth.cpp" \
        "$src/goto_protocol/src/message.cpp"
      ;;
  esac
}

flags_of() {
  case $1 in
    mif) echo "-I$src/map_processing/include -I$src/warehouse_geometry/include $(pkg-config --cflags cairo) -I/usr/include/eigen3" ;;
    order) echo "-I$src/mission_planner/include $(pkg-config --cflags tinyxml2)" ;;
    goto_*) echo "-I$src/goto_protocol/include" ;;
    web_request) echo "-I$src/warehouse_web/include -I$src/goto_protocol/include -DWAREHOUSE_WEB_WWW=\"$PWD/$src/warehouse_web/www\"" ;;
  esac
}

libs_of() {
  case $1 in
    mif) echo "$(pkg-config --libs cairo) -lyaml-cpp" ;;
    order) pkg-config --libs tinyxml2 ;;
    goto_* | web_request) echo "-lcrypto" ;;  # auth.cpp: HMAC-SHA256 (OpenSSL's libcrypto)
  esac
}

# Compiles one source to an object with -fsanitize=fuzzer-no-link, unless it is newer than the
# source and every header of its package (a header change rebuilds the package).
compile() {
  local name=$1 source=$2 object
  object=$out/obj/$name/$(basename "${source%.cpp}").o
  local newest
  newest=$(find "$source" "$(dirname "$(dirname "$source")")/include" -newer "$object" 2>/dev/null | head -1 || true)
  if [ -f "$object" ] && [ -z "$newest" ]; then return 0; fi
  mkdir -p "$(dirname "$object")"
  # shellcheck disable=SC2046
  nice "$CXX" "${CXXFLAGS[@]}" -fsanitize=fuzzer-no-link $(flags_of "$name") -c "$source" -o "$object"
}

build() {
  local name package
  for name in "$@"; do
    package=$(package_of "$name")
    local harness=$src/$package/fuzz/${name}_fuzzer.cpp
    mapfile -t sources < <(sources_of "$name")
    # At most JOBS compilers at a time (the machine is shared); any failure fails the build.
    local pids=() s
    for s in "${sources[@]}" "$harness"; do
      while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
      compile "$name" "$s" &
      pids+=($!)
    done
    for s in "${pids[@]}"; do wait "$s"; done
    local objects=()
    for s in "${sources[@]}" "$harness"; do objects+=("$out/obj/$name/$(basename "${s%.cpp}").o"); done
    # shellcheck disable=SC2046
    nice "$CXX" "${CXXFLAGS[@]}" -fsanitize=fuzzer "${objects[@]}" $(libs_of "$name") -o "$out/${name}_fuzzer"
    echo "fuzz.sh: built $out/${name}_fuzzer"
  done
}

corpus_of() { echo "$src/$(package_of "$1")/fuzz/corpus/$1"; }
dict_args() {
  local dict
  dict=$src/$(package_of "$1")/fuzz/$1.dict
  if [ -f "$dict" ]; then echo "-dict=$dict"; fi
}

# One fuzzer for FUZZ_SECONDS; its log in $out/<name>.log; the last status line echoed.
run_one() {
  local name=$1 work=$out/corpus/$1 status=0
  mkdir -p "$work" "$out/artifacts"
  # -timeout: one input taking seconds is a hang; -rss_limit_mb: a blow-up is a bug too.
  # shellcheck disable=SC2046
  nice "$out/${name}_fuzzer" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$out/artifacts/$name-" $(dict_args "$name") \
    "$work" "$(corpus_of "$name")" >"$out/$name.log" 2>&1 || status=$?
  local done_line
  done_line=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$out/$name.log" | tail -1 || true)
  if [ $status -ne 0 ]; then
    echo "fuzz.sh: $name FAILED (exit $status): see $out/$name.log and $out/artifacts/"
    grep -E 'ERROR|SUMMARY|terminate' "$out/$name.log" | head -5 || true
  else
    echo "fuzz.sh: $name ok: $done_line"
  fi
  return $status
}

# JOBS fuzzers at a time, FUZZ_SECONDS each; fails if any failed.
run() {
  echo "fuzz.sh: ${FUZZ_SECONDS}s each, $JOBS at a time: $*"
  local name pids=() status=0 pid
  for name in "$@"; do
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
    run_one "$name" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
  return $status
}

# Edge coverage only (-use_counters=0): hit counts would keep several hundred near-duplicates.
# Inputs named regression-* (what found a bug) stay whatever their coverage.
merge() {
  local name
  for name in "$@"; do
    local corpus tmp
    corpus=$(corpus_of "$name")
    tmp=$out/merge/$name
    rm -rf "$tmp" && mkdir -p "$tmp" "$corpus" "$out/corpus/$name"
    nice "$out/${name}_fuzzer" -merge=1 -use_counters=0 -max_len=8192 "$tmp" "$corpus" "$out/corpus/$name" \
      >"$out/$name-merge.log" 2>&1
    find "$corpus" -name 'regression-*' -exec cp {} "$tmp/" \;
    rm -rf "$corpus" && mv "$tmp" "$corpus"
    echo "fuzz.sh: $name corpus: $(find "$corpus" -type f | wc -l) files, $(du -sb "$corpus" | cut -f1) bytes"
  done
}

command=${1:-run}
shift || true
names=("$@")
if [ ${#names[@]} -eq 0 ]; then names=("${all[@]}"); fi
mkdir -p "$out"
case $command in
  build) build "${names[@]}" ;;
  run) build "${names[@]}" && run "${names[@]}" ;;
  merge) merge "${names[@]}" ;;
  *) echo "usage: tools/fuzz.sh build|run|merge [mif order goto_codec goto_session]" >&2; exit 2 ;;
esac
