#!/usr/bin/env python3
"""`make fidelity`: how well warehousim predicts the physical run. S1, S2 and S3 of vmac2011 in the ODE world
(FIDELITY_RUNS runs each, default 3, the whole ROS graph as `make ode-table` runs it) beside warehousim's 10-seed
means with config/ode_calibrated.yaml (`make calibrate`) and with the paper's discrete model (the defaults, Table
III's). Prints the table of makespans and their ratios and writes it into README.md between its fidelity markers.
About 2 minutes of wall time per ODE run. Never fails on time; fails if an ODE run does not deliver cleanly.
The ODE runs' figures are kept in catkin_ws/build/fidelity_ode.json; FIDELITY_REUSE=1 takes them from there and
runs only warehousim (after a change to its model).
"""
import json
import os
import re
import subprocess

from calibrate import read_numbers
from ode_table import ROOT, mmss, run, shortfall, write_section

SIM = os.path.join(ROOT, "catkin_ws/devel/lib/warehousim/warehousim")
CALIBRATED = os.path.join(ROOT, "catkin_ws/src/warehousim/config/ode_calibrated.yaml")
KEPT = os.path.join(ROOT, "catkin_ws/build/fidelity_ode.json")


def des(scenario, *options):
    out = subprocess.run([SIM, "--map", os.path.join(ROOT, "maps/vmac2011.mif"), "--orders",
                          os.path.join(ROOT, "orders", scenario), "--runs", "10"] + list(options),
                         capture_output=True, text=True, check=True).stdout
    return float(re.findall(r"^distance_m=.* time_s=([0-9.]+)", out, re.M)[-1])


def load_options():
    """The ODE world's pallet as warehousim options (from the calibrated file), for the paper's model too: both
    models run the same lanes, built for the loaded footprint."""
    numbers = read_numbers(CALIBRATED)
    return [arg for name in ("load_length", "load_width") for arg in ("--set", "%s=%g" % (name, numbers[name]))]


def main():
    runs = int(os.environ.get("FIDELITY_RUNS", "3"))
    kept = {}
    if os.environ.get("FIDELITY_REUSE") == "1":
        with open(KEPT) as f:
            kept = json.load(f)
    rows = ["| scenario | ODE runs | ODE mean | warehousim, calibrated | ratio | warehousim, paper's model | ratio | "
            "closest approach in ODE |",
            "|---|---|---|---|---|---|---|---|"]
    failed, measured = [], {}
    for scenario in ["s1", "s2", "s3"]:
        ode = kept[scenario] if kept else [run(scenario) for _ in range(runs)]
        for f in ode:
            failed += shortfall(scenario, f)
        times = [float(f["time_s"]) for f in ode]
        mean = sum(times) / len(times)
        calibrated, paper = des(scenario, "--params", CALIBRATED), des(scenario, *load_options())
        rows.append("| %s | %s | %s | %s | %.2f | %s | %.2f | %.3f m |" % (
            scenario.upper(), ", ".join(mmss(t) for t in times), mmss(mean), mmss(calibrated), calibrated / mean,
            mmss(paper), paper / mean, min(f["closest_m"] for f in ode)))
        print(rows[-1], flush=True)
        measured[scenario] = ode
        if not kept:  # after each scenario, so that a run cut short keeps what it measured
            os.makedirs(os.path.dirname(KEPT), exist_ok=True)
            with open(KEPT, "w") as f:
                json.dump(measured, f)
    write_section("fidelity", rows, failed)

if __name__ == "__main__":
    main()
