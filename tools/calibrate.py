#!/usr/bin/env python3
"""`make calibrate`: warehousim's parameters for predicting the ODE run (config/ode_calibrated.yaml).

Runs S1 in the ODE world with the whole ROS graph (or reads the bags given as arguments, recorded with
`warehouse.launch record:=true`) and measures from /vehicle_states:
- lift_up_s, lift_down_s: how long vehicles stay LIFTING, as the scheduler sees it (GoTo round trips included);
- the moving seconds per metre driven, over all vehicles: what cruising, braking, bends, turns in place and the
  creep into stations cost on the ODE floor.
The controller's limits are read from agv_controller's config/default.yaml, which the ODE runs load (accel,
yaw_accel, the angle above which it turns in place, the speed it rounds bends at). What the discrete model still leaves out
(curvature limits on curved lanes, the precise stop at stations, a loaded vehicle's slower start) is folded into
one fitted figure: the cruise `speed` at which warehousim's moving seconds per metre on S1 (10 seeds) equal the
ODE runs'. Prints what it measured and writes the file, and the same motion for the control side of the ODE
runs (warehouse_bringup/config/ode_motion.yaml: the scheduler's timed plans and the planner's time costs); never
fails on time.
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIM = os.path.join(ROOT, "catkin_ws/devel/lib/warehousim/warehousim")
OUT = os.path.join(ROOT, "catkin_ws/src/warehousim/config/ode_calibrated.yaml")
MOTION = os.path.join(ROOT, "catkin_ws/src/warehouse_bringup/config/ode_motion.yaml")
LIFTING = 3
CONTROLLER_CONFIG = os.path.join(ROOT, "catkin_ws/src/agv_controller/config/default.yaml")
WORLD_CONFIG = os.path.join(ROOT, "catkin_ws/src/ode_simulator/config/default.yaml")
BEND_ANGLE = 0.15  # rad: bends sharper than this are rounded at bend_radius (agv_controller's path follower)


def read_numbers(path):
    """The numbers of a flat yaml file (name: value), by name."""
    config = {}
    with open(path) as f:
        for line in f:
            name, _, value = line.split("#")[0].partition(":")
            try:
                config[name.strip()] = float(value)
            except ValueError:
                pass  # not a number: a frame name, a flag
    return config


def world_load():
    """The pallet the ODE world puts on its vehicles (ode_simulator's config/default.yaml), in warehousim's names."""
    config = read_numbers(WORLD_CONFIG)
    return {"load_length": config["pallet_length_m"], "load_width": config["pallet_width_m"]}


def controller_limits():
    """agv_controller's limits as the ODE runs load them (its config/default.yaml), in warehousim's names."""
    config = read_numbers(CONTROLLER_CONFIG)
    return {"accel": config["max_accel"], "yaw_accel": config["max_yaw_accel"],
            "turn_threshold": config["turn_in_place_angle"], "bend_angle": BEND_ANGLE,
            # Round a bend at bend_radius no faster than the yaw rate allows.
            "bend_speed": config["max_yaw_rate"] * config["bend_radius"], "approach_speed": config["approach_speed"]}


def record_s1(directory):
    # warehouse.launch writes the bag to $PWD, which cwd= alone does not change.
    subprocess.run(["roslaunch", "--screen", "warehouse_bringup", "warehouse.launch", "sim:=ode", "scenario:=s1",
                    "record:=true"], cwd=directory, env=dict(os.environ, PWD=directory), capture_output=True,
                   text=True, check=False)
    bags = glob.glob(os.path.join(directory, "*.bag"))
    if not bags:
        sys.exit("calibrate: the ODE run of S1 left no bag in " + directory)
    return bags


def measure(bags):
    """Lift durations (up, down) and moving seconds per metre, from the bags' last vehicle states."""
    import rosbag  # Debian's python3-rosbag, on /usr/bin/python3's path

    ups, downs, moving, metres = [], [], 0.0, 0.0
    for path in bags:
        state, since, last = {}, {}, {}
        with rosbag.Bag(path) as bag:
            for _, msg, _ in bag.read_messages(topics=["/vehicle_states"]):
                for s in msg.vehicles:
                    t = s.header.stamp.to_sec()
                    before = state.get(s.vehicle)
                    if before != LIFTING and s.state == LIFTING:
                        since[s.vehicle] = (t, s.loaded)
                    elif before == LIFTING and s.state != LIFTING and s.vehicle in since:
                        start, loaded = since.pop(s.vehicle)
                        (downs if loaded else ups).append(t - start)
                    state[s.vehicle] = s.state
                    last[s.vehicle] = s
        moving += sum(s.moving_s for s in last.values())
        metres += sum(s.distance_m for s in last.values())
    if not ups or not downs or metres <= 0.0:
        sys.exit("calibrate: the bags hold no lifts or no driving: " + " ".join(bags))
    return sum(ups) / len(ups), sum(downs) / len(downs), moving / metres, len(ups) + len(downs)


def des_seconds_per_metre(params_file, speed):
    out = subprocess.run([SIM, "--map", os.path.join(ROOT, "maps/vmac2011.mif"), "--orders",
                          os.path.join(ROOT, "orders/s1"), "--runs", "10", "--params", params_file, "--speed",
                          str(speed), "--vehicle-stats"], capture_output=True, text=True, check=True).stdout
    moving = sum(float(m) for m in re.findall(r" moving_s=([0-9.]+)", out))
    metres = sum(float(m) for m in re.findall(r" distance_m=([0-9.]+)", out.split("\ndistance_m=")[0]))
    return moving / metres


def write(path, values, note):
    with open(path, "w") as f:
        f.write("# warehousim's parameters for predicting the ODE run, written by `make calibrate` "
                "(tools/calibrate.py).\n# %s\n# Every other parameter keeps config/default.yaml's value.\n" % note)
        for name, value in values.items():
            f.write("%s: %.3f\n" % (name, value))


def main():
    bags = sys.argv[1:]
    if not bags:
        bags = record_s1(tempfile.mkdtemp(prefix="calibrate_"))
    lift_up, lift_down, ode_spm, lifts = measure(bags)
    print("calibrate: %d lifts, up %.2f s, down %.2f s; ODE moving %.3f s per metre (%d bags)" %
          (lifts, lift_up, lift_down, ode_spm, len(bags)))
    controller = controller_limits()
    values = dict(controller, lift_up_s=lift_up, lift_down_s=lift_down, **world_load())
    # Bisection on the cruise speed: seconds per metre fall as it rises.
    lo, hi = 0.2, 0.5
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        trial = f.name
    write(trial, values, "trial")
    for _ in range(8):
        mid = 0.5 * (lo + hi)
        spm = des_seconds_per_metre(trial, mid)
        lo, hi = (lo, mid) if spm < ode_spm else (mid, hi)
    values["speed"] = 0.5 * (lo + hi)
    spm = des_seconds_per_metre(trial, values["speed"])
    os.unlink(trial)
    write(OUT, values, "Measured from %d lifts and %.3f s per metre moving in ODE; speed fitted to it "
          "(warehousim S1: %.3f s per metre)." % (lifts, ode_spm, spm))
    with open(MOTION) as f:
        header = "".join(line for line in f if line.startswith("#"))
    with open(MOTION, "w") as f:
        f.write(header)
        f.write("map_processing:\n  vehicle_speed: %.3f  # m/s: the cruise speed at which warehousim moves as many "
                "seconds per metre as ODE\n  vehicle_turn_threshold: %.1f  # rad: the controller drives through bends "
                "up to this\n  lift_up_s: %.3f  # s, lifting as the scheduler sees it (GoTo round trips included)\n"
                "  lift_down_s: %.3f  # s, lowering\n" %
                (values["speed"], controller["turn_threshold"], lift_up, lift_down))
    print("calibrate: speed %.3f m/s gives warehousim %.3f s per metre; wrote %s and %s" %
          (values["speed"], spm, OUT, MOTION))


if __name__ == "__main__":
    main()
