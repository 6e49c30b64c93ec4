#!/usr/bin/env bash
# Whether the planner should give busy vehicles their next mission early (--dispatch-busy 1) or idle ones only
# (0, the default): batch runs with the default supervisor (tpg) on HALLS generated halls (maps/generate.py
# seeds 1..HALLS, default 120, one vehicle per dock) and on S1-S3 of maps/vmac2011 (10 seeds). Prints the mean
# time / lb_tight_s of each policy over the halls, how many halls each wins, and the scenarios' mean times.
# Part of `make bench`; never fails on time.
set -uo pipefail
cd "$(dirname "$0")/.."
sim=${SIM:-catkin_ws/devel/lib/warehousim/warehousim}
halls=${HALLS:-120}
work=${WORK:-catkin_ws/build/halls}
field() { grep -o " $1=[0-9.]*" | head -1 | cut -d= -f2; }
n=0 r0=0 r1=0 w0=0 w1=0 broken=0
for seed in $(seq 1 "$halls"); do
  dir=$work/$seed
  [ -f "$dir/hall.mif" ] || /usr/bin/python3 maps/generate.py --seed "$seed" --out "$dir" >/dev/null
  a=$($sim --map "$dir/hall.mif" --orders "$dir/orders" --dispatch-busy 0 2>&1 | grep " time_s=")
  b=$($sim --map "$dir/hall.mif" --orders "$dir/orders" --dispatch-busy 1 2>&1 | grep " time_s=")
  t0=$(echo " $a" | field time_s) t1=$(echo " $b" | field time_s) lb=$(echo " $a" | field lb_tight_s)
  if [ -z "$t0" ] || [ -z "$t1" ] || [ -z "$lb" ]; then
    broken=$((broken + 1))
    echo "  hall $seed: no figures ($a | $b)"
    continue
  fi
  read -r n r0 r1 w0 w1 < <(awk -v n=$n -v r0=$r0 -v r1=$r1 -v w0=$w0 -v w1=$w1 -v t0="$t0" -v t1="$t1" -v lb="$lb" \
    'BEGIN { print n + 1, r0 + t0 / lb, r1 + t1 / lb, w0 + (t0 < t1), w1 + (t1 < t0) }')
done
awk -v n=$n -v r0=$r0 -v r1=$r1 -v w0=$w0 -v w1=$w1 -v broken=$broken 'BEGIN {
  printf "dispatch_compare halls=%d idle_only_time_over_lb_tight=%.3f busy_too=%.3f idle_only_better=%d busy_too_better=%d no_figures=%d\n",
    n, r0 / n, r1 / n, w0, w1, broken }'
for s in s1 s2 s3; do
  for db in 0 1; do
    echo "  vmac2011 $s dispatch-busy=$db: $($sim --map maps/vmac2011.mif --orders orders/$s --dispatch-busy $db --runs 10 2>&1 |
      grep -o ' time_s=[0-9.]*')"
  done
done
