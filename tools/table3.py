#!/usr/bin/env python3
"""Prints the README's Table III: our warehousim rows beside the paper's WHSim rows.

Runs `warehousim` (the batch simulator) for every scenario, planner, supervisor and release
policy on maps/vmac2011 with 4 vehicles, and prints one Markdown table. `make table` runs it.
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WAREHOUSIM = os.path.join(ROOT, "catkin_ws", "devel", "lib", "warehousim", "warehousim")
PAPER = {  # Table III, WHSim rows: distance m, time, waiting %
    "s1": ("818", "6:51", "11.64"),
    "s2": ("793", "7:56", "14.74"),
    "s3": ("814", "7:33", "15.33"),
}
PLANNERS = ["munkres_sa", "munkres", "greedy", "cyclic", "max_demand"]
SUPERVISORS = ["modified_banker", "banker", "lookahead"]
RELEASES = ["on_group_done", "on_pickup"]


def run(scenario, planner, supervisor, release):
    out = subprocess.run(
        [WAREHOUSIM, "--map", os.path.join(ROOT, "maps", "vmac2011.mif"),
         "--orders", os.path.join(ROOT, "orders", scenario), "--planner", planner,
         "--supervisor", supervisor, "--release", release],
        capture_output=True, text=True, check=False)
    lines = out.stdout.strip().splitlines()
    if not lines:
        sys.exit("warehousim failed: " + out.stderr)
    figures = dict(item.split("=") for item in lines[0].split())
    figures["loading"] = " ".join(line.split(": ")[1] for line in lines[1:])
    figures["clean"] = out.returncode == 0
    return figures


def mmss(seconds):
    seconds = int(round(float(seconds)))
    return "%d:%02d" % (seconds // 60, seconds % 60)


def main():
    print("| scenario | planner | supervisor | release | distance | time | time / lb | pallets | idle | waiting "
          "| incidents | loading (T1 T2) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for scenario in ["s1", "s2", "s3"]:
        distance, time, waiting = PAPER[scenario]
        print("| %s | paper WHSim | modified banker | on group done | %s m | %s | | 12 | | %s%% | | |"
              % (scenario.upper(), distance, time, waiting))
        for planner in PLANNERS:
            for supervisor in SUPERVISORS:
                for release in RELEASES:
                    f = run(scenario, planner, supervisor, release)
                    incidents = int(f["deadlocks"]) + int(f["collisions"]) + int(f["order_violations"])
                    print("| %s | %s | %s | %s | %.0f m | %s | %.2f | %s | %s%% | %s%% | %d%s | %s |" % (
                        scenario.upper(), planner, supervisor, release, float(f["distance_m"]),
                        mmss(f["time_s"]), float(f["time_s"]) / float(f["lb_s"]), f["pallets"],
                        f["idle_pct"], f["waiting_pct"], incidents, "" if f["clean"] else " (failed)",
                        f["loading"]))


if __name__ == "__main__":
    main()
