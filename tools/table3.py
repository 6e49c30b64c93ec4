#!/usr/bin/env python3
"""Table III: our warehousim rows beside the paper's WHSim rows, written by one command.

Runs `warehousim` (the batch simulator) for every scenario, planner, supervisor and release
policy on maps/vmac2011 with 4 vehicles, and each supervisor on the sample halls (maps/dock_row,
maps/cross_dock, one vehicle per dock); writes the whole table to docs/table3.md, and into README.md
the summary (munkres_sa, each supervisor with its default release: on_pickup with tpg, the paper's
on_group_done with the others)
between its table3 markers and the halls between its halls markers. `make table` runs it.
"""
import concurrent.futures
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WAREHOUSIM = os.path.join(ROOT, "catkin_ws", "devel", "lib", "warehousim", "warehousim")
PAPER = {  # Table III, WHSim rows: distance m, time, waiting %, idle %, Truck-2's loading (Table II)
    "s1": ("818", "6:51", "11.64", "0", "CBCACA"),
    "s2": ("793", "7:56", "14.74", "1.78", "BA-CCA-A"),
    "s3": ("814", "7:33", "15.33", "3.43", "ABC-CA-A"),
}
PLANNERS = ["munkres_sa", "munkres", "greedy", "cyclic", "max_demand"]
SUPERVISORS = ["tpg", "modified_banker", "banker", "lookahead"]
RELEASES = ["on_group_done", "on_pickup"]


# The sample halls beside vmac2011 (maps/make_samples.py): map and orders, run with one vehicle per dock.
HALLS = [
    ("dock_row", 6, "rack rows, six docks 2 m apart on 0.8 m spurs (issue 15)"),
    ("cross_dock", 5, "cross-dock, doors on two sides"),
]


def run(scenario, planner, supervisor, release, hall="vmac2011", runs=1, single_lane=False):
    out = subprocess.run(
        [WAREHOUSIM, "--map", os.path.join(ROOT, "maps", hall + ".mif"),
         "--orders", os.path.join(ROOT, "orders", scenario), "--planner", planner,
         "--supervisor", supervisor, "--release", release, "--runs", str(runs)] +
        (["--single-lane"] if single_lane else []),
        capture_output=True, text=True, check=False)
    lines = out.stdout.strip().splitlines()
    if not lines:
        sys.exit("warehousim failed: " + out.stderr)
    figures = dict(item.split("=") for item in lines[0].split())
    figures["loading"] = " ".join(line.split(": ")[1] for line in lines[1:])
    figures["clean"] = out.returncode == 0
    return figures


def default_release(supervisor):
    """The release policy a supervisor runs with by default (warehousim's selectSupervisor, the launch files)."""
    return "on_pickup" if supervisor == "tpg" else "on_group_done"


def mmss(seconds):
    seconds = int(round(float(seconds)))
    return "%d:%02d" % (seconds // 60, seconds % 60)


def full_table(results):
    rows = ["| scenario | planner | supervisor | release | distance | time | time / lb | time / lb_tight | pallets "
            "| idle | waiting | incidents | loading (T1 T2) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for scenario in ["s1", "s2", "s3"]:
        distance, time, waiting = PAPER[scenario][:3]
        rows.append("| %s | paper WHSim | modified banker | on group done | %s m | %s | | | 12 | | %s%% | | |"
                    % (scenario.upper(), distance, time, waiting))
        for (sc, planner, supervisor, release), f in results.items():
            if sc != scenario:
                continue
            rows.append("| %s | %s | %s | %s | %.0f m | %s | %.2f | %.2f | %s | %s%% | %s%% | %d%s | %s |" % (
                scenario.upper(), planner, supervisor, release, float(f["distance_m"]), mmss(f["time_s"]),
                float(f["time_s"]) / float(f["lb_s"]), float(f["time_s"]) / float(f["lb_tight_s"]), f["pallets"],
                f["idle_pct"], f["waiting_pct"],
                incidents(f), "" if f["clean"] else " (failed)", f["loading"]))
    return rows


# (supervisor, single-lane aisles, label): the default two one-way lanes in vmac2011's 2.2 m aisles, and the
# single two-way lane per aisle of the paper's network, to show what the lanes change.
SUMMARY = [("tpg", False, "ours, tpg (default)"), ("tpg", True, "ours, tpg, single-lane aisles"),
           ("modified_banker", False, "ours, modified Banker"),
           ("modified_banker", True, "ours, modified Banker, single-lane aisles (the paper's network)"),
           ("lookahead", False, "ours, lookahead")]


def summary_table(results, single, means):
    rows = ["| scenario | run | distance | time | 10-seed mean time | time / lb_tight | idle | waiting | incidents "
            "| loading T2 |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for scenario in ["s1", "s2", "s3"]:
        distance, time, waiting, idle, loading = PAPER[scenario]
        rows.append("| %s | paper WHSim | %s m | %s | | | %s%% | %s%% | | %s |"
                    % (scenario.upper(), distance, time, idle, waiting, loading))
        for supervisor, single_lane, label in SUMMARY:
            f = single[(scenario, supervisor)] if single_lane else results[
                (scenario, "munkres_sa", supervisor, default_release(supervisor))]
            mean = means[(scenario, supervisor, single_lane)]
            rows.append("| %s | %s | %.0f m | %s | %s | %.2f | %s%% | %s%% | %d | %s |" % (
                scenario.upper(), label, float(f["distance_m"]), mmss(f["time_s"]), mmss(mean["time_s"]),
                float(f["time_s"]) / float(f["lb_tight_s"]), f["idle_pct"], f["waiting_pct"], incidents(f),
                f["loading"].split(" ")[-1]))
    return rows


def pallets_ordered(scenario):
    total = 0
    directory = os.path.join(ROOT, "orders", scenario)
    for name in os.listdir(directory):
        if name.endswith(".xml"):
            for pallet in ET.parse(os.path.join(directory, name)).getroot().iter("pallet"):
                total += int(pallet.get("quantity"))
    return total


def halls_table(results):
    rows = ["| hall | supervisor | vehicles | pallets | distance | time | time / lb_tight | idle | waiting | incidents |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for hall, docks, _ in HALLS:
        for supervisor in SUPERVISORS:
            f = results[(hall, "munkres_sa", supervisor, default_release(supervisor))]
            rows.append("| %s | %s | %d | %s | %.0f m | %s | %.2f | %s%% | %s%% | %d%s |" % (
                hall, supervisor, docks, f["pallets"], float(f["distance_m"]),
                mmss(f["time_s"]), float(f["time_s"]) / float(f["lb_tight_s"]), f["idle_pct"], f["waiting_pct"],
                incidents(f), "" if f["clean"] else " (failed)"))
    return rows


def replace_section(text, marker, body):
    updated, count = re.subn(r"(<!-- %s:begin -->\n)(?:.*?\n)?(<!-- %s:end -->)" % (marker, marker),
                             lambda m: m.group(1) + body + "\n" + m.group(2), text, flags=re.S)
    if count != 1:
        sys.exit("README.md: no <!-- %s:begin --> ... <!-- %s:end --> section" % (marker, marker))
    return updated


def incidents(f):
    return int(f["deadlocks"]) + int(f["collisions"]) + int(f["order_violations"])


def run_all(jobs):
    """Runs {key: run() arguments} a process per core at a time; {key: figures}."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        futures = {key: pool.submit(run, *args, **kwargs) for key, (args, kwargs) in jobs.items()}
        return {key: future.result() for key, future in futures.items()}


def main():
    jobs = {}
    for scenario in ["s1", "s2", "s3"]:
        for planner in PLANNERS:
            for supervisor in SUPERVISORS:
                for release in RELEASES:
                    jobs[("all", scenario, planner, supervisor, release)] = (
                        (scenario, planner, supervisor, release), {})
    for hall, _, _ in HALLS:
        for supervisor in SUPERVISORS:
            jobs[("all", hall, "munkres_sa", supervisor, default_release(supervisor))] = (
                (hall, "munkres_sa", supervisor, default_release(supervisor)), {"hall": hall})
    for scenario in ["s1", "s2", "s3"]:
        for supervisor, single_lane, _ in SUMMARY:
            if single_lane:
                jobs[("single", scenario, supervisor)] = (
                    (scenario, "munkres_sa", supervisor, default_release(supervisor)), {"single_lane": True})
            jobs[("mean", scenario, supervisor, single_lane)] = (
                (scenario, "munkres_sa", supervisor, default_release(supervisor)),
                {"runs": 10, "single_lane": single_lane})
    done = run_all(jobs)
    results = {key[1:]: f for key, f in done.items() if key[0] == "all"}
    single = {key[1:]: f for key, f in done.items() if key[0] == "single"}
    means = {key[1:]: f for key, f in done.items() if key[0] == "mean"}
    full = "\n".join(full_table(results)) + "\n"
    halls = "\n".join(halls_table(results))
    with open(os.path.join(ROOT, "docs", "table3.md"), "w") as f:
        f.write("# Table III, every configuration\n\nWritten by `make table` (tools/table3.py): batch runs of "
                "warehousim on maps/vmac2011 (two one-way lanes in its 2.2 m aisles, the default), 4 vehicles at "
                "0.5 m/s, seed 1.\n\n" + full +
                "\n## The sample halls\n\nmaps/dock_row and maps/cross_dock (maps/make_samples.py) with their "
                "orders, one vehicle per dock, munkres_sa, each supervisor with its default release, seed 1.\n\n" + halls + "\n")
    readme = os.path.join(ROOT, "README.md")
    with open(readme) as f:
        text = f.read()
    text = replace_section(text, "table3", "\n".join(summary_table(results, single, means)))
    text = replace_section(text, "halls", halls)
    with open(readme, "w") as f:
        f.write(text)
    print(full + "\n" + halls)
    ordered = {scenario: pallets_ordered(scenario) for scenario in {key[0] for key in results}}
    failed = [key for key, f in list(results.items()) + list(single.items())
              if not f["clean"] or int(f["pallets"]) != ordered[key[0]]]
    if failed:
        sys.exit("runs that did not deliver everything cleanly: %s" % failed)


if __name__ == "__main__":
    main()
