#!/usr/bin/env python3
"""S1 across hosts (issue 13, item 4): the system split as it runs on several machines, each part in a
network namespace of its own, joined by a switch (tests/netns_hosts.py):

  master    roscore
  control   warehouse_bringup control.launch: map, planner, scheduler (GoTo server on its own
            address, port 0: a free one), warehouse_status
  sim       warehousim fleet.launch: the discrete simulator and its 4 vehicles, each a GoTo client
            of control's address over TCP, authenticated with the fleet key
  operator  tests/netns_observer.py: watches the run over the network and tells this script

The DES vehicles are sessions of the one simulator process, so the simulator's host is the
vehicles' host, and its link is the vehicles' link. Every host has its own ROS_HOME (where a
launch would create a local key of its own), so the run authenticates only because the one key
file, made here, is passed to control and simulator by path.

Two runs of S1 (maps/vmac2011, orders/s1, 4 AGVs), each on a fresh master:
  s1_across_hosts  12 pallets delivered once each, loading order kept, 0 collisions and 0 deadlocks
                   (warehousim's monitor), control's warehouse_status agreeing, and the figures of a
                   batch run of the same seed (one process, no ROS, no network);
  s1_link_cut      after the 4th delivery the simulator's eth0 goes down for 10 s: nothing is
                   delivered meanwhile, the vehicles' sessions time out, and after the link is back
                   they reconnect and the run completes with the same outcome (not the batch
                   figures: the cut costs time).

--sim ode (by hand, not in make test: about 4 minutes a run) lays out what docker/compose.yaml
does instead: the ODE world on the simulator's host and each vehicle (agv_controller and
goto_bridge, vehicle_bringup/launch/vehicle.launch) on a host of its own with its own derived key
(goto_key derive), 8 hosts in all; its runs assert the outcome as tests/ode_check.py does (the
trucks' own count agreeing with warehouse_status, no ODE contact), and the cut takes agv_2's link
down: agv_2 goes offline and comes back, and the run completes.

Namespaces are named after this process's PID, the hosts' subnet derived from it (harmless if two
runs shared one: each run's switch is its own), the master's port picked free on its host and the
GoTo port by the scheduler: two runs at once do not collide. Everything is removed on every exit
path (SIGKILL of this script aside). Skipped, not failed, when network namespaces cannot be made
(not root). Timeouts only guard against hangs; no wall-clock figure is asserted.

  tests/netns_s1.py [--sim des|ode] [--xunit FILE] [--keep-logs]    (after `source catkin_ws/devel/setup.bash`, as root)

Exit status 0 if every run passed or the test was skipped. `make test` runs it (CMakeLists.txt of
warehouse_bringup) and writes FILE, a JUnit result.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import netns_hosts  # noqa: E402  (beside this file)

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
MAP = os.path.join(REPO, "maps", "vmac2011.mif")
ORDERS = os.path.join(REPO, "orders", "s1")
OBSERVER = os.path.join(os.path.dirname(os.path.realpath(__file__)), "netns_observer.py")
PALLETS = 12
CUT_AFTER_DELIVERED = 4
CUT_S = 10.0
VEHICLES = ["agv_1", "agv_2", "agv_3", "agv_4"]  # one per dock of vmac2011, as the launches number them
PALLET = ("1.2", "0.8")  # m, control.launch's default load: the simulated fleet and the batch run carry it too
# Hang guards only (wall seconds): with des the whole test takes about a minute.
START_TIMEOUT_S = 120.0
RUN_TIMEOUT_S = {"des": 300.0, "ode": 1500.0}
PYTHON = "/usr/bin/python3"  # the ROS modules' interpreter, whatever python3 is first on PATH


class TestFailure(Exception):
    pass


class Interrupted(BaseException):
    """A signal: not an Exception, so no test case takes it for its own failure."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


def check(condition, message):
    if not condition:
        raise TestFailure(message)


class ObserverEvents:
    """The observer's JSON lines, read by a thread; every event is kept with its arrival time, in
    order (the metrics of two hosts come in either order)."""

    def __init__(self, process, log_path):
        self.process = process
        self.changed = threading.Condition()
        self.seen = []  # (wall time, event)
        self.ended = False
        self.log = open(log_path, "w")
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.process.stdout:
            self.log.write(line)
            self.log.flush()
            try:
                event = json.loads(line)
            except ValueError:
                continue  # a stray print of rospy's
            if isinstance(event, dict) and "event" in event:
                with self.changed:
                    self.seen.append((time.time(), event))
                    self.changed.notify_all()
        with self.changed:
            self.ended = True
            self.changed.notify_all()

    def wait(self, name, timeout_s, waiting_for, where=lambda event: True):
        """The first event called name that where() accepts, once it has come."""
        deadline = time.time() + timeout_s
        with self.changed:
            while True:
                for _, event in self.seen:
                    if event["event"] == name and where(event):
                        return event
                check(not self.ended, "the observer ended before '%s' (%s)" % (name, waiting_for))
                left = deadline - time.time()
                check(left > 0, "hang guard: no '%s' from the observer in %.0f s (%s)" % (name, timeout_s, waiting_for))
                self.changed.wait(left)

    def between(self, name, start, end):
        with self.changed:
            return [e for t, e in self.seen if e["event"] == name and start <= t < end]

    def all(self, name):
        with self.changed:
            return [e for _, e in self.seen if e["event"] == name]


class S1AcrossHosts:
    def __init__(self, net, work, sim):
        self.net = net
        self.work = work
        self.sim = sim
        # des: the simulator's host is the vehicles' (one process plays them all); ode: one each.
        self.vehicle_hosts = ["sim"] if sim == "des" else VEHICLES
        self.cut_host = "sim" if sim == "des" else "agv_2"
        self.run_timeout_s = RUN_TIMEOUT_S[sim]
        for role in ["master", "control", "sim"] + (VEHICLES if sim == "ode" else []) + ["operator"]:
            self.net.add_host(role)
        self.key_file = os.path.join(work, "goto_fleet.key")
        subprocess.run(["rosrun", "goto_protocol", "goto_key", "new", self.key_file], check=True)
        if sim == "ode":  # a robot holds its own key, never the fleet key
            for vehicle in VEHICLES:
                subprocess.run(["rosrun", "goto_protocol", "goto_key", "derive", self.key_file, vehicle,
                                self.vehicle_key(vehicle)], check=True)
        print("netns_s1: hosts %s on the switch %s; fleet key %s" % (
            ", ".join("%s=%s (%s)" % (h.role, h.address, h.netns) for h in self.net.hosts.values()),
            self.net.switch, self.key_file), flush=True)

    def host_env(self, role, master_uri, run):
        host = self.net.hosts[role]
        home = os.path.join(self.work, run, role, "ros_home")
        env = dict(os.environ)
        env.pop("ROS_HOSTNAME", None)  # it would win over ROS_IP
        env.update(ROS_IP=host.address, ROS_MASTER_URI=master_uri, ROS_HOME=home, ROS_LOG_DIR=os.path.join(home, "log"),
                   PATH="/usr/bin:/bin:/usr/sbin:/sbin:" + env.get("PATH", ""), PYTHONUNBUFFERED="1")
        os.makedirs(home, exist_ok=True)
        return env

    def vehicle_key(self, vehicle):
        return os.path.join(self.work, vehicle + ".key")

    def free_port(self, role):
        """A port free on the host's address, asked of the host itself."""
        host = self.net.hosts[role]
        code = "import socket; s = socket.socket(); s.bind(('%s', 0)); print(s.getsockname()[1])" % host.address
        out = subprocess.run(["ip", "netns", "exec", host.netns, PYTHON, "-c", code], check=True,
                             stdout=subprocess.PIPE, text=True).stdout
        return int(out)

    def log(self, run, name):
        path = os.path.join(self.work, run, name + ".log")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        return path

    def run(self, name, cut):
        """One S1 run across the hosts: the observer's events, warehousim's and warehouse_status's
        final metrics, and when the link was cut and restored (None without a cut)."""
        net = self.net
        master = net.hosts["master"]
        uri = "http://%s:%d" % (master.address, self.free_port("master"))
        control_address = net.hosts["control"].address
        started = time.time()
        observer = net.start_piped("operator", [PYTHON, OBSERVER], self.host_env("operator", uri, name),
                                   self.log(name, "operator.stderr"))
        events = ObserverEvents(observer, self.log(name, "operator"))
        net.start("master", ["roscore", "-p", uri.rsplit(":", 1)[1]], self.host_env("master", uri, name),
                  self.log(name, "master"))
        events.wait("master_ready", START_TIMEOUT_S, "roscore on %s" % uri)
        # exit_when_done false on both sides: this script ends the run once the observer has it all.
        net.start("control", ["roslaunch", "--screen", "warehouse_bringup", "control.launch", "map:=" + MAP,
                              "orders:=" + ORDERS, "goto_address:=" + control_address, "port:=0",
                              "fleet_key_file:=" + self.key_file, "exit_when_done:=false"],
                  self.host_env("control", uri, name), self.log(name, "control"))
        port = events.wait("control_ready", START_TIMEOUT_S, "control.launch's scheduler")["port"]
        events.wait("ready", START_TIMEOUT_S, "the observer's subscriptions to control")
        self.start_fleet(name, uri, control_address)
        print("netns_s1: %s: master %s, GoTo %s:%d, fleet started after %.1f s" % (
            name, uri, control_address, port, time.time() - started), flush=True)
        cut_at = restored_at = None
        if cut:
            delivered = events.wait("delivered", self.run_timeout_s, "deliveries before the cut",
                                    lambda e: e["count"] >= CUT_AFTER_DELIVERED)
            net.cut(self.cut_host)
            cut_at = time.time()
            print("netns_s1: %s: %s's eth0 down after %d deliveries" % (name, self.cut_host, delivered["count"]),
                  flush=True)
            time.sleep(CUT_S)
            net.restore(self.cut_host)
            restored_at = time.time()
            print("netns_s1: %s: %s's eth0 up again" % (name, self.cut_host), flush=True)
        if self.sim == "des":
            metrics = events.wait("metrics", self.run_timeout_s, "warehousim's final metrics")
            status = events.wait("status_metrics", START_TIMEOUT_S, "warehouse_status's complete metrics")
        else:  # the ODE world keeps no figures: warehouse_status's are the run's
            delivered = events.wait("status_all_delivered", self.run_timeout_s, "every pallet delivered")
            status = metrics = events.wait("status_metrics", START_TIMEOUT_S,
                                           "complete after every pallet was delivered: %s" % delivered)
        wall = time.time() - started
        time.sleep(1.0)  # the simulator's last events and the last state changes, for the record
        net.stop_all()
        print("netns_s1: %s: time_s=%.1f pallets=%d in %.1f s wall; loading %s" % (
            name, metrics["time_s"], metrics["pallets"], wall, " ".join(metrics["loading"])), flush=True)
        self.check_keys(name)
        return events, metrics, status, cut_at, restored_at

    def start_fleet(self, name, uri, control_address):
        """The simulator, and with ode the vehicles, each on its host. Port 0: the fleet reads
        control's bound port from the master."""
        if self.sim == "des":
            self.net.start("sim", ["roslaunch", "--screen", "warehousim", "fleet.launch", "scenario:=" + ORDERS,
                                   "host:=" + control_address, "port:=0", "fleet_key_file:=" + self.key_file,
                                   "exit_when_done:=false", "load_length:=" + PALLET[0], "load_width:=" + PALLET[1]],
                           self.host_env("sim", uri, name), self.log(name, "sim"))
            return
        # As warehouse.launch sim:=ode runs it (and docker/compose.yaml, at real_time_factor 1).
        self.net.start("sim", ["roslaunch", "--screen", "ode_simulator", "ode_simulator.launch", "map:=" + MAP,
                               "real_time_factor:=4", "laser:=false", "wait_for_controllers:=true",
                               "max_control_lag_s:=0.1", "clock_rate_hz:=50", "pallet_length_m:=" + PALLET[0],
                               "pallet_width_m:=" + PALLET[1]],
                       self.host_env("sim", uri, name), self.log(name, "sim"))
        for vehicle in VEHICLES:
            self.net.start(vehicle, ["roslaunch", "--screen", "vehicle_bringup", "vehicle.launch", "vehicle:=" + vehicle,
                                     "host:=" + control_address, "port:=0", "key_file:=" + self.vehicle_key(vehicle)],
                           self.host_env(vehicle, uri, name), self.log(name, vehicle))

    def check_keys(self, run):
        for role in self.net.hosts:
            local = os.path.join(self.work, run, role, "ros_home", "goto_fleet.key")
            check(not os.path.exists(local), "%s made a local key (%s): the key file was not passed by path" %
                  (role, local))

    def check_outcome(self, events, metrics, status):
        if self.sim == "ode":
            self.check_trucks(events, status)
        check(metrics["complete"], "the order did not complete: %s" % metrics)
        check(metrics["pallets"] == PALLETS and metrics["pallets_ordered"] == PALLETS,
              "pallets %d of %d (ordered %d)" % (metrics["pallets"], PALLETS, metrics["pallets_ordered"]))
        source = "warehousim's monitor" if self.sim == "des" else "warehouse_status"
        for name in ("deadlocks", "collisions", "order_violations"):
            check(metrics[name] == 0, "%s: %s=%d" % (source, name, metrics[name]))
        check(metrics["time_s"] >= metrics["lb_s"] and metrics["time_s"] >= metrics["lb_tight_s"],
              "time_s below a lower bound: %s" % metrics)
        # Control's own view, from its host: the same pallets, in the same loading order.
        check(status["complete"] and status["pallets"] == PALLETS, "warehouse_status: %s" % status)
        check(status["deadlocks"] == 0 and status["order_violations"] == 0, "warehouse_status: %s" % status)
        check(sorted(status["loading"]) == sorted(metrics["loading"]),
              "loading: warehouse_status %s, warehousim %s" % (status["loading"], metrics["loading"]))
        # Once each, as control's scheduler told a third host: one delivery per mission, none lost.
        check(not events.all("missed"), "pallet_events the operator's host never got: %s" % events.all("missed"))
        delivered = [e["mission_id"] for e in events.all("delivered")]
        check(len(delivered) == PALLETS and len(set(delivered)) == PALLETS,
              "pallet_events DELIVERED: %d for %d missions %s" % (len(delivered), len(set(delivered)), delivered))

    def check_trucks(self, events, status):
        """ODE: the simulator's own witnesses, as tests/ode_check.py reads them."""
        collisions = events.all("collision")
        check(not collisions, "ODE contacts: %s" % collisions[:3])
        counted = {}
        for e in events.all("truck_counted"):
            counted.setdefault(e["truck"], []).append(e["pallet_type"])
        scheduler_view = {}
        for line in status["loading"]:
            # Table II notation: the last pallet loaded first, stops separated by '-'.
            truck, sequence = line.split(": ")
            scheduler_view[truck] = list(reversed(sequence.replace("-", "")))
        check(counted == scheduler_view, "the trucks counted %s, warehouse_status %s" % (counted, scheduler_view))

    def test_s1_across_hosts(self):
        events, metrics, status, _, _ = self.run("s1_across_hosts", cut=False)
        self.check_outcome(events, metrics, status)
        if self.sim == "ode":
            return  # the batch run is warehousim's
        batch = batch_run(self.work)
        for name, tolerance in (("distance_m", 1e-3), ("time_s", 1e-3), ("idle_pct", 1e-3), ("waiting_pct", 1e-3),
                                ("lb_s", 0.01), ("lb_tight_s", 0.01)):
            check(abs(metrics[name] - batch[name]) <= tolerance,
                  "%s=%r across hosts, %r in the batch run" % (name, metrics[name], batch[name]))
        batch_loading = sorted("%s: %s" % kv for kv in batch["loading"].items())
        check(sorted(metrics["loading"]) == batch_loading,
              "loading %s across hosts, %s in the batch run" % (metrics["loading"], batch_loading))

    def test_s1_link_cut(self):
        events, metrics, status, cut_at, restored_at = self.run("s1_link_cut", cut=True)
        check(not events.between("status_metrics" if self.sim == "ode" else "metrics", 0.0, restored_at),
              "the run ended before the link came back: the cut was not mid-run")
        if self.sim == "des":
            # A second for what was on its way when the link went down (the test reads the 4th
            # delivery, then cuts: a 5th may be under way), then nothing: no report can reach the
            # scheduler. (With ode the other vehicles' hosts stay on the network.)
            during = events.between("delivered", cut_at + 1.0, restored_at)
            check(not during, "delivered while the simulator was cut off: %s" % during)
        offline = {e["vehicle"] for e in events.between("offline", cut_at, restored_at)}
        check(offline, "no vehicle went offline in %.0f s without its link (heartbeat timeout 3 s)" % CUT_S)
        if self.sim == "ode":
            check(self.cut_host in offline, "%s's link was cut, but offline went: %s" % (self.cut_host, sorted(offline)))
        back = {e["vehicle"] for e in events.between("online", restored_at, time.time() + 1)}
        check(offline <= back, "offline during the cut: %s; back online after it: %s" % (sorted(offline), sorted(back)))
        with open(os.path.join(self.work, "s1_link_cut", "control.log"), errors="replace") as f:
            resumed = f.read().count("resumed its session")
        print("netns_s1: s1_link_cut: offline during the cut: %s; all back (%d sessions resumed)" % (
            ", ".join(sorted(offline)), resumed), flush=True)
        self.check_outcome(events, metrics, status)


def batch_run(work):
    out = os.path.join(work, "batch.json")
    subprocess.run(["rosrun", "warehousim", "warehousim", "--map", MAP, "--orders", ORDERS, "--seed", "1", "--json",
                    out, "--set", "load_length=" + PALLET[0], "--set", "load_width=" + PALLET[1]], check=True,
                   stdout=subprocess.DEVNULL, timeout=120)
    with open(out) as f:
        return json.load(f)[0]


def write_xunit(path, cases):
    """cases: (name, seconds, None | ("failure" | "skipped", message))."""
    suite = ET.Element("testsuite", name="netns_s1", tests=str(len(cases)), errors="0",
                       failures=str(sum(1 for c in cases if c[2] and c[2][0] == "failure")),
                       skipped=str(sum(1 for c in cases if c[2] and c[2][0] == "skipped")),
                       time="%.1f" % sum(c[1] for c in cases))
    for name, seconds, outcome in cases:
        case = ET.SubElement(suite, "testcase", classname="netns_s1.S1AcrossHosts", name=name, time="%.1f" % seconds)
        if outcome:
            ET.SubElement(case, outcome[0], message=outcome[1].splitlines()[0][:200]).text = outcome[1]
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    ET.ElementTree(suite).write(path, encoding="utf-8", xml_declaration=True)


def print_log_tails(work):
    for root, _, files in sorted(os.walk(work)):
        for name in sorted(files):
            if name.endswith(".log") and "ros_home" not in root:
                path = os.path.join(root, name)
                with open(path, errors="replace") as f:
                    lines = f.readlines()[-25:]
                print("---- %s (last %d lines)" % (os.path.relpath(path, work), len(lines)))
                sys.stdout.writelines(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", choices=["des", "ode"], default="des",
                        help="the simulator: des (make test), or ode, with every vehicle on a host of its own")
    parser.add_argument("--xunit", help="write a JUnit result here")
    parser.add_argument("--keep-logs", action="store_true", help="keep the work directory even if every run passed")
    args = parser.parse_args()
    names = ["s1_across_hosts", "s1_link_cut"]

    reason = netns_hosts.netns_unavailable()
    if reason:
        print("netns_s1: SKIPPED: %s" % reason, flush=True)
        if args.xunit:
            write_xunit(args.xunit, [(n, 0.0, ("skipped", "network namespaces unavailable: " + reason)) for n in names])
        return 0

    # SIGINT, SIGTERM or SIGHUP (Ctrl-C, a timeout, a closed terminal) end the test like a failure,
    # cleanup included. Handled, SIGINT is also not left ignored for the children (as it is in a
    # background job): roslaunch stops its nodes on it.
    def interrupt(signum, _):
        raise Interrupted(signum)

    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, interrupt)
    work = tempfile.mkdtemp(prefix="netns_s1_")
    cases, net, status = [], None, None
    started = time.time()
    pid = os.getpid()
    try:
        net = netns_hosts.HostNetwork("whnet%d" % pid, "10.%d.%d" % ((pid >> 8) & 255, pid & 255))
        test = S1AcrossHosts(net, work, args.sim)
        for name in names:
            begin = time.time()
            try:
                getattr(test, "test_" + name)()
                outcome = None
                print("netns_s1: %s: passed (%.1f s)" % (name, time.time() - begin), flush=True)
            except Exception as e:  # noqa: BLE001  (every failure is reported, the next run still goes)
                detail = traceback.format_exc() if not isinstance(e, TestFailure) else str(e)
                outcome = ("failure", detail)
                print("netns_s1: %s: FAILED: %s" % (name, detail), flush=True)
                net.stop_all()
            cases.append((name, time.time() - begin, outcome))
    except Interrupted as e:
        status = 128 + e.signum
        print("netns_s1: interrupted by signal %d: cleaning up" % e.signum, flush=True)
        done = {c[0] for c in cases}
        cases += [(n, 0.0, ("failure", "interrupted by signal %d" % e.signum)) for n in names if n not in done]
    except Exception:  # noqa: BLE001  (the network itself could not be built)
        detail = traceback.format_exc()
        print("netns_s1: FAILED to set up: %s" % detail, flush=True)
        cases = [(n, 0.0, ("failure", "setup: " + detail)) for n in names]
    finally:
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, signal.SIG_IGN)  # a second signal must not cut the cleanup short
        if net is not None:
            net.close()
    failed = any(c[2] for c in cases)
    if failed:
        print_log_tails(work)
    if args.xunit:
        write_xunit(args.xunit, cases)
    if failed or args.keep_logs:
        print("netns_s1: logs kept in %s" % work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    print("netns_s1: %s in %.1f s" % ("FAILED" if failed else "passed", time.time() - started), flush=True)
    return status or (1 if failed else 0)


if __name__ == "__main__":
    sys.exit(main())
