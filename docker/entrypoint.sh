#!/usr/bin/env bash
# Runs a command inside the built workspace's environment (containers of compose.yaml).
set -e
# shellcheck disable=SC1091
source /warehouse/catkin_ws/devel/setup.bash
exec "$@"
