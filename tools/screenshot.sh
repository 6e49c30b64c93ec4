#!/usr/bin/env bash
# `make screenshot`: rviz with the shipped config (warehouse_bringup/rviz/warehouse.rviz) on a running DES
# system, in a virtual X display (Xvfb), saved as a PNG once the run is well under way.
#   tools/screenshot.sh [OUT.png]   default docs/rviz.png
# SCENARIO (s1), AT_S (virtual seconds into the run, 200), RTF (virtual s per wall s, 10), SIZE (1400x900, the window of warehouse.rviz).
# Its own ROS master, display and GoTo port: it collides with nothing else on the host.
set -o pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
out=$(realpath -m "${1:-docs/rviz.png}")
scenario=${SCENARIO:-s1}
at_s=${AT_S:-200}
rtf=${RTF:-10}
size=${SIZE:-1400x900}
for tool in Xvfb xwd xwdtopnm pnmtopng rviz roslaunch; do
  command -v $tool >/dev/null || { echo "screenshot: $tool is missing (tools/apt-packages.txt)"; exit 2; }
done
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u
export ROS_HOME=${ROS_HOME:-$PWD/catkin_ws/build/ros_home}
display=90
while [ -e /tmp/.X11-unix/X$display ] || [ -e /tmp/.X$display-lock ]; do display=$((display + 1)); done
master=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
log=$(mktemp)
Xvfb ":$display" -screen 0 "${size}x24" -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
cleanup() {
  [ -n "${launch:-}" ] && kill -INT "$launch" 2>/dev/null && wait "$launch" 2>/dev/null
  kill "$xvfb" 2>/dev/null
}
trap cleanup EXIT
sleep 1
export DISPLAY=:$display LIBGL_ALWAYS_SOFTWARE=1
ROS_MASTER_URI=http://127.0.0.1:$master roslaunch -p "$master" --screen warehouse_bringup warehouse.launch \
  sim:=des scenario:="$scenario" rviz:=true des_real_time_factor:="$rtf" exit_when_done:=false >"$log" 2>&1 &
launch=$!
# Wait for virtual time to reach AT_S (the fleet publishes /clock), then for rviz to draw.
deadline=$(($(date +%s) + 300))
while :; do
  now=$(ROS_MASTER_URI=http://127.0.0.1:$master timeout 5 rostopic echo -n 1 /clock/clock/secs 2>/dev/null | head -1)
  [ -n "$now" ] && [ "$now" -ge "$at_s" ] && break
  if [ "$(date +%s)" -gt $deadline ] || ! kill -0 $launch 2>/dev/null; then
    echo "screenshot: the run did not reach t=$at_s s; log: $log"
    exit 1
  fi
  sleep 1
done
sleep 2
mkdir -p "$(dirname "$out")"
xwd -root -display ":$display" -silent | xwdtopnm 2>/dev/null | pnmtopng > "$out" || { echo "screenshot: capture failed"; exit 1; }
echo "screenshot: $out at t=${now} s of $scenario"
rm -f "$log"
