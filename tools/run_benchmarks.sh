#!/usr/bin/env bash
# `make bench`: runs every benchmark program of the packages (devel/lib/<pkg>/*_bench) and prints
# their figures. Benchmarks never fail on time.
set -uo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
found=0
for bench in catkin_ws/devel/lib/*/*_bench; do
  [ -x "$bench" ] || continue
  found=1
  echo "== $(basename "$(dirname "$bench")")/$(basename "$bench")"
  (cd "$(pwd)" && "$bench") || echo "   (exited with status $?)"
done
[ $found -eq 1 ] || echo "no benchmark programs built yet"
