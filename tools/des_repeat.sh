#!/usr/bin/env bash
# Repeats the DES run of a scenario through the whole ROS graph and the GoTo TCP interface N times and
# counts the launches whose figures (metrics row and loading lines) equal the batch run's of the same
# seed. Run by `make bench` (not by `make test`): it takes about 15 s per launch.
#
#   tools/des_repeat.sh [N] [--load] [--scenario S] [-- extra warehouse.launch args]
#
# --load runs a busy loop per core beside the launches, as a loaded machine would. Every launch has
# its own ROS master on a free port and its own GoTo port (port:=0), so it collides with nothing.
# Exit status 0 only if every launch matched.
set -o pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:$PATH
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u

runs=20
load=0
scenario=s1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --load) load=1 ;;
    --scenario) scenario=$2; shift ;;
    --) shift; extra=("$@"); break ;;
    *) runs=$1 ;;
  esac
  shift
done

work=$(mktemp -d)
busy=()
cleanup() {
  for pid in "${busy[@]}"; do kill "$pid" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT

free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
# The figures of a run: the metrics row and the loading lines, as warehousim prints them.
figures() { grep -E '^(distance_m=|Truck-)' | sort; }

rosrun warehousim warehousim --map maps/vmac2011.mif --orders "orders/$scenario" | figures > "$work/batch"
echo "batch:"
sed 's/^/  /' "$work/batch"

if [ $load -eq 1 ]; then
  for _ in $(seq "$(nproc)"); do
    (while :; do :; done) &
    busy+=($!)
  done
  echo "load: ${#busy[@]} busy loops"
fi

matched=0
for k in $(seq "$runs"); do
  master=$(free_port)
  start=$(date +%s.%N)
  ROS_HOME=$work/ros_home ROS_MASTER_URI=http://127.0.0.1:$master timeout 300 \
    roslaunch -p "$master" --screen warehouse_bringup warehouse.launch sim:=des scenario:="$scenario" port:=0 \
    "${extra[@]}" > "$work/launch.log" 2>&1
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  figures < "$work/launch.log" > "$work/run"
  if cmp -s "$work/batch" "$work/run"; then
    matched=$((matched + 1))
    printf 'launch %d: match (%.1f s)\n' "$k" "$wall"
  else
    printf 'launch %d: DIFFERENT (%.1f s): %s\n' "$k" "$wall" "$(tr '\n' ' ' < "$work/run")"
    cp "$work/launch.log" "/tmp/des_repeat_${scenario}_launch_$k.log"
    echo "  (log kept in /tmp/des_repeat_${scenario}_launch_$k.log)"
  fi
done
echo "des_repeat: scenario=$scenario load=$load launches=$runs matched=$matched"
[ "$matched" -eq "$runs" ]
