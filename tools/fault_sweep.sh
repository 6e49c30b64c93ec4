#!/usr/bin/env bash
# Batch runs of S1 and S3 with one vehicle's link cut (vehicle_faults.h offline=START+DURATION), one that
# stops a while (pause=) and one that is slow (slow=), for every supervisor: each vehicle, several starts and
# durations; then generated halls (maps/generate.py, HALLS: seeds 1-20) with up to 3 vehicles, a cut link, and
# a paused vehicle beside a slow one. Prints per supervisor and fault kind the runs and how many did not deliver
# every pallet in order without an incident (with the failing arguments). Part of `make bench`; never fails on
# time.
set -uo pipefail
cd "$(dirname "$0")/.."
sim=catkin_ws/devel/lib/warehousim/warehousim
[ -x $sim ] || { echo "fault_sweep: build first ($sim)"; exit 2; }
for supervisor in tpg banker modified_banker lookahead; do
  for kind in offline pause slow; do
    runs=0 fails=0
    for v in 1 2 3 4; do
      for t in 30 100 200 300; do
        for d in 20 60; do
          case $kind in
            slow) fault="agv_$v:slow=0.$((t / 100 + d / 20 + 2))" ;;  # 0.3 to 0.8
            *) fault="agv_$v:$kind=$t+$d" ;;
          esac
          for s in s1 s3; do
            runs=$((runs + 1))
            out=$($sim --map maps/vmac2011.mif --orders orders/$s --supervisor $supervisor --faults "$fault" 2>&1 | grep "^distance")
            if ! echo "$out" | grep -q "pallets=12 .*deadlocks=0 collisions=0 order_violations=0"; then
              fails=$((fails + 1))
              echo "  failed: --supervisor $supervisor --orders orders/$s --faults $fault: $out"
            fi
          done
        done
      done
    done
    echo "fault_sweep supervisor=$supervisor kind=$kind runs=$runs failed=$fails"
  done
done
halls=${HALLS:-20}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for supervisor in tpg banker modified_banker lookahead; do
  runs=0 fails=0
  for seed in $(seq 1 "$halls"); do
    dir=$scratch/$seed
    [ -f "$dir/hall.mif" ] || /usr/bin/python3 maps/generate.py --seed "$seed" --out "$dir" >/dev/null
    docks=$(grep -c '"Dock' "$dir/hall.mid")
    vehicles=$((docks < 3 ? docks : 3))
    for fault in "agv_1:offline=$((seed * 10))+40" "agv_$vehicles:pause=$((seed * 15))+60,agv_1:slow=0.5"; do
      runs=$((runs + 1))
      # Exit 0: every pallet delivered in loading order and nothing the monitor objects to.
      out=$($sim --map "$dir/hall.mif" --orders "$dir/orders" --supervisor $supervisor --vehicles $vehicles \
        --faults "$fault" 2>&1)
      rc=$?
      if [ $rc -ne 0 ]; then
        out=$(echo "$out" | grep -E "^distance|collision|deadlock" | head -3 | tr '\n' ' ')
        fails=$((fails + 1))
        echo "  failed (exit $rc): hall $seed --supervisor $supervisor --vehicles $vehicles --faults $fault: $out"
      fi
    done
  done
  echo "fault_sweep halls=$halls supervisor=$supervisor runs=$runs failed=$fails"
done
