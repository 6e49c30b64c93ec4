#!/usr/bin/env python3
"""Table III's ODE rows: S1, S2 and S3 in the ODE physics world (4 AGVs, each with its own
agv_controller and goto_bridge, the whole ROS graph), beside the paper's USARSim rows, with the
wall time each run took. Writes them into README.md between its ode-table markers.
`make ode-table` runs it (about 5 minutes per scenario on 2 cores). It fails (after writing the table)
unless every run delivered its 12 pallets with zero contacts, deadlocks and loading-order violations:
S2 and S3 in ODE are checked here, S1 also by `make test` (tests/ode_s1.test).
"""
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = {  # Table III, USARSim rows: distance m, time, waiting %
    "s1": ("814", "20:40", "20.64"),
    "s2": ("801", "21:35", "21.3"),
    "s3": ("788", "18:12", "14.08"),
}


def mmss(seconds):
    seconds = int(round(float(seconds)))
    return "%d:%02d" % (seconds // 60, seconds % 60)


def run(scenario):
    start = time.time()
    out = subprocess.run(["roslaunch", "--screen", "warehouse_bringup", "warehouse.launch", "sim:=ode",
                          "scenario:=" + scenario, "port:=0"],
                         capture_output=True, text=True, check=False)
    wall = time.time() - start
    rows = [line for line in out.stdout.splitlines() if line.startswith("warehouse_status: distance_m=")]
    if not rows:
        sys.exit("the ODE run of %s did not finish:\n%s" % (scenario, out.stdout[-3000:]))
    figures = dict(item.split("=") for item in rows[-1].split(": ", 1)[1].split())
    trucks = [line.split(": ")[-1] for line in out.stdout.splitlines()
              if line.startswith("warehouse_status: Truck-")]
    figures["loading"] = trucks[-1] if trucks else ""
    figures["wall"] = wall
    closest = re.findall(r"ode_simulator: closest approach ([0-9.]+) m", out.stdout)
    figures["closest_m"] = float(closest[-1]) if closest else float("nan")
    return figures


def shortfall(scenario, f):
    """[a line naming the run] if it did not deliver its 12 pallets cleanly, else []."""
    if (int(f["pallets"]) != 12 or int(f["collisions"]) or int(f["deadlocks"]) or int(f["order_violations"])):
        return ["%s: %s" % (scenario, " ".join("%s=%s" % kv for kv in sorted(f.items())))]
    return []


def write_section(marker, rows, failed):
    """Writes rows into README.md between <!-- marker:begin --> and <!-- marker:end -->, then fails if any run
    fell short (the table is written either way)."""
    readme = os.path.join(ROOT, "README.md")
    with open(readme) as f:
        text = f.read()
    updated, count = re.subn(r"(<!-- %s:begin -->\n).*?(<!-- %s:end -->)" % (marker, marker),
                             lambda m: m.group(1) + "\n".join(rows) + "\n" + m.group(2), text, flags=re.S)
    if count != 1:
        sys.exit("README.md: no <!-- %s:begin --> ... <!-- %s:end --> section" % (marker, marker))
    with open(readme, "w") as f:
        f.write(updated)
    if failed:
        sys.exit("ODE runs short of the outcome:\n" + "\n".join(failed))


def main():
    rows = ["| scenario | run | distance | time | time / lb | waiting | collisions | deadlocks | wall time |",
            "|---|---|---|---|---|---|---|---|---|"]
    failed = []
    for scenario in ["s1", "s2", "s3"]:
        distance, t, waiting = PAPER[scenario]
        rows.append("| %s | paper USARSim | %s m | %s | | %s%% | | | |" % (scenario.upper(), distance, t, waiting))
        f = run(scenario)
        rows.append("| %s | ours, ODE | %.0f m | %s | %.2f | %s%% | %s | %s | %s |" % (
            scenario.upper(), float(f["distance_m"]), mmss(f["time_s"]), float(f["time_s"]) / float(f["lb_s"]),
            f["waiting_pct"], f["collisions"], f["deadlocks"], mmss(f["wall"])))
        print(rows[-1], flush=True)
        failed += shortfall(scenario, f)
    write_section("ode-table", rows, failed)


if __name__ == "__main__":
    main()
