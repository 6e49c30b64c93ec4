#!/usr/bin/env bash
# Compares two sets of warehousim options (policies of the planner or the scheduler) on HALLS generated halls
# (maps/generate.py seeds 1..HALLS, default 120, one vehicle per dock) and on S1-S3 of maps/vmac2011 (10 seeds):
# the mean time / lb_tight_s of each over the halls, how many halls each wins, the halls where a run is not
# clean (a deadlock, a collision, a loading-order violation, or the two delivering different counts), and the
# scenarios' mean times.
#   tools/compare_options.sh NAME_A "OPTIONS_A" NAME_B "OPTIONS_B"
#   tools/compare_options.sh idle_only "--dispatch-busy 0" busy_too "--dispatch-busy 1"
# SIM_A and SIM_B (default SIM, the devel build) compare two builds instead, e.g. SIM_A a wrapper that runs an older
# warehousim with its libraries on LD_LIBRARY_PATH. Part of `make bench` (tools/run_benchmarks.sh); never fails on time.
set -uo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 4 ]; then
  echo "usage: $0 NAME_A \"OPTIONS_A\" NAME_B \"OPTIONS_B\"" >&2
  exit 2
fi
name_a=$1 opts_a=$2 name_b=$3 opts_b=$4
sim=${SIM:-catkin_ws/devel/lib/warehousim/warehousim}
sim_a=${SIM_A:-$sim} sim_b=${SIM_B:-$sim}
halls=${HALLS:-120}
work=${WORK:-catkin_ws/build/halls}
field() { grep -o " $1=[0-9.]*" | head -1 | cut -d= -f2; }
# Clean: nothing collided or deadlocked and the loading order held (both sides must also deliver alike).
clean() { echo " $1" | grep -q " deadlocks=0 collisions=0 order_violations=0"; }
n=0 ra=0 rb=0 wa=0 wb=0 broken=0 dirty=0
for seed in $(seq 1 "$halls"); do
  dir=$work/$seed
  [ -f "$dir/hall.mif" ] || /usr/bin/python3 maps/generate.py --seed "$seed" --out "$dir" >/dev/null
  # shellcheck disable=SC2086  # the options are words
  a=$($sim_a --map "$dir/hall.mif" --orders "$dir/orders" $opts_a 2>&1 | grep " time_s=")
  # shellcheck disable=SC2086
  b=$($sim_b --map "$dir/hall.mif" --orders "$dir/orders" $opts_b 2>&1 | grep " time_s=")
  ta=$(echo " $a" | field time_s) tb=$(echo " $b" | field time_s) lb=$(echo " $a" | field lb_tight_s)
  if [ -z "$ta" ] || [ -z "$tb" ] || [ -z "$lb" ]; then
    broken=$((broken + 1))
    echo "  hall $seed: no figures ($a | $b)"
    continue
  fi
  pa=$(echo " $a" | field pallets) pb=$(echo " $b" | field pallets)
  if ! clean "$a" || ! clean "$b" || [ "$pa" != "$pb" ]; then
    dirty=$((dirty + 1))
    echo "  hall $seed: not clean or not alike ($name_a: $a | $name_b: $b)"
  fi
  read -r n ra rb wa wb < <(awk -v n=$n -v ra=$ra -v rb=$rb -v wa=$wa -v wb=$wb -v ta="$ta" -v tb="$tb" -v lb="$lb" \
    'BEGIN { print n + 1, ra + ta / lb, rb + tb / lb, wa + (ta < tb), wb + (tb < ta) }')
done
awk -v n=$n -v ra=$ra -v rb=$rb -v wa=$wa -v wb=$wb -v broken=$broken -v dirty=$dirty -v a="$name_a" -v b="$name_b" 'BEGIN {
  printf "compare_options halls=%d %s_time_over_lb_tight=%.3f %s_time_over_lb_tight=%.3f %s_better=%d %s_better=%d no_figures=%d not_clean=%d\n",
    n, a, ra / n, b, rb / n, a, wa, b, wb, broken, dirty }'
for s in s1 s2 s3; do
  for side in a b; do
    if [ $side = a ]; then name=$name_a opts=$opts_a run=$sim_a; else name=$name_b opts=$opts_b run=$sim_b; fi
    # shellcheck disable=SC2086
    echo "  vmac2011 $s $name: $($run --map maps/vmac2011.mif --orders orders/$s $opts --runs 10 2>&1 |
      grep -o ' time_s=[0-9.]*')"
  done
done
