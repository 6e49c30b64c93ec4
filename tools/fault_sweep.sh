#!/usr/bin/env bash
# Batch runs of S1 and S3 with one vehicle's link cut (vehicle_faults.h offline=START+DURATION), one that
# stops a while (pause=), one that is slow (slow=), one whose bridge dies and comes back (restart=) and one that
# breaks down for good (break=START), for every supervisor: each vehicle, several starts and durations; then
# generated halls (maps/generate.py, HALLS: seeds 1-20) with up to 3 vehicles, a cut link, a paused vehicle
# beside a slow one, a breakdown and a bridge restart. Prints per
# supervisor and fault kind the runs and how many did not deliver every pallet in order without an incident
# (with the failing arguments); after a breakdown, every pallet delivered or reported with its reason (exit 0),
# and how many were delivered. KINDS (all five; empty: none) limits the kinds of the first part. Part of
# `make bench`; never fails on time.
set -uo pipefail
cd "$(dirname "$0")/.."
sim=${SIM:-catkin_ws/devel/lib/warehousim/warehousim}  # SIM: another build, e.g. a copy swept while this one is rebuilt
[ -x $sim ] || { echo "fault_sweep: build first ($sim)"; exit 2; }
for supervisor in tpg banker modified_banker lookahead; do
  for kind in ${KINDS-offline pause slow restart break}; do
    runs=0 fails=0 delivered=0
    for v in 1 2 3 4; do
      for t in 30 100 200 300; do
        for d in 20 60; do
          case $kind in
            slow) fault="agv_$v:slow=0.$((t / 100 + d / 20 + 2))" ;;  # 0.3 to 0.8
            break) fault="agv_$v:break=$((t + d - 20))" ;;
            *) fault="agv_$v:$kind=$t+$d" ;;
          esac
          for s in s1 s3; do
            runs=$((runs + 1))
            out=$($sim --map maps/vmac2011.mif --orders orders/$s --supervisor $supervisor --faults "$fault" 2>&1)
            rc=$?
            out=$(echo "$out" | grep "^distance")
            delivered=$((delivered + $(echo "$out" | sed -n 's/.* pallets=\([0-9]*\).*/\1/p')))
            if [ $kind = break ]; then
              expected="deadlocks=0 collisions=0 order_violations=0"  # and exit 0: the rest reported
            else
              expected="pallets=12 .*deadlocks=0 collisions=0 order_violations=0"
            fi
            if [ $rc -ne 0 ] || ! echo "$out" | grep -q "$expected"; then
              fails=$((fails + 1))
              echo "  failed: --supervisor $supervisor --orders orders/$s --faults $fault: $out"
            fi
          done
        done
      done
    done
    echo "fault_sweep supervisor=$supervisor kind=$kind runs=$runs failed=$fails delivered=$delivered/$((runs * 12))"
  done
done
halls=${HALLS:-20}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for supervisor in tpg banker modified_banker lookahead; do
  runs=0 fails=0 broken_delivered=0 broken_reported=0
  for seed in $(seq 1 "$halls"); do
    dir=$scratch/$seed
    [ -f "$dir/hall.mif" ] || /usr/bin/python3 maps/generate.py --seed "$seed" --out "$dir" >/dev/null
    docks=$(grep -c '"Dock' "$dir/hall.mid")
    vehicles=$((docks < 3 ? docks : 3))
    for fault in "agv_1:offline=$((seed * 10))+40" "agv_$vehicles:pause=$((seed * 15))+60,agv_1:slow=0.5" \
      "agv_$vehicles:break=$((seed * 20))" "agv_1:restart=$((seed * 12))+20"; do
      runs=$((runs + 1))
      # Exit 0: every pallet delivered in loading order (or, after a breakdown, reported) and nothing the monitor
      # objects to.
      out=$($sim --map "$dir/hall.mif" --orders "$dir/orders" --supervisor $supervisor --vehicles $vehicles \
        --faults "$fault" 2>&1)
      rc=$?
      if [[ $fault == *break=* ]]; then
        broken_delivered=$((broken_delivered + $(echo "$out" | sed -n 's/^distance.* pallets=\([0-9]*\).*/\1/p')))
        broken_reported=$((broken_reported + $(echo "$out" | grep -c "not deliverable")))
      fi
      if [ $rc -ne 0 ]; then
        out=$(echo "$out" | grep -E "^distance|collision|deadlock" | head -3 | tr '\n' ' ')
        fails=$((fails + 1))
        echo "  failed (exit $rc): hall $seed --supervisor $supervisor --vehicles $vehicles --faults $fault: $out"
      fi
    done
  done
  echo "fault_sweep halls=$halls supervisor=$supervisor runs=$runs failed=$fails" \
    "after_breakdowns delivered=$broken_delivered reported=$broken_reported"
done
