#!/usr/bin/env python3
"""The operator's page with a large fleet (make bench): maps/xl with VEHICLES (200) vehicles through the full ROS
graph in warehousim at 4x real time (--real-time-factor), orders streaming in, the page open in headless Chromium and CLIENTS (3) more
WebSocket clients, for SECONDS (60) of wall time. Prints what the page rendered per second (its frames), what each
client received per second, the frames' size, and the CPU share of warehouse_web's node and of Chromium (of one
core). Figures only: it never fails on time.

  tools/web_bench.py [--vehicles N] [--clients K] [--seconds S]
"""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))
from web_page_check import Browser  # noqa: E402  (the test's DevTools client)

import websocket  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cpu_seconds(pids):
    """utime + stime of the processes (and their threads), in s."""
    total = 0
    tick = os.sysconf("SC_CLK_TCK")
    for pid in pids:
        try:
            fields = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()
            total += int(fields[11]) + int(fields[12])
        except (OSError, IndexError):
            pass
    return total / tick


def pids_of(pattern):
    out = subprocess.run(["pgrep", "-f", pattern], capture_output=True, text=True).stdout.split()
    return [int(p) for p in out]


def with_descendants(root):
    """root and every process below it (Chromium's renderer, GPU and utility processes)."""
    parent = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                parent[int(entry)] = int(open("/proc/%s/stat" % entry).read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError):
                pass
    out, frontier = [root], [root]
    while frontier:
        frontier = [pid for pid, ppid in parent.items() if ppid in frontier]
        out += frontier
    return out


def client(url, seconds, counts, sizes):
    ws = websocket.create_connection(url, timeout=10)
    end = time.time() + seconds
    n = 0
    while time.time() < end:
        frame = ws.recv()
        n += 1
        sizes.append(len(frame))
    counts.append(n / seconds)
    ws.close()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--vehicles", type=int, default=200)
    parser.add_argument("--clients", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--real-time-factor", type=float, default=4.0,
                        help="warehousim's virtual s per wall s: fast enough that the state changes more often than "
                             "the page's rate, so every frame the server may send has news")
    args = parser.parse_args()

    orders = tempfile.mkdtemp(prefix="web_bench_orders_")
    with open(os.path.join(orders, "truck1.xml"), "w") as f:
        f.write('<truckOrder truck="Truck-1"><stop id="1"><pallet type="A" quantity="2"/></stop></truckOrder>\n')
    master = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % master)
    launch = subprocess.Popen(
        ["roslaunch", "-p", str(master), "warehouse_bringup", "warehouse.launch", "sim:=des",
         "map:=" + os.path.join(ROOT, "maps", "xl.mif"), "orders:=" + orders, "vehicles:=%d" % args.vehicles,
         "stream:=3000", "duration:=100000", "des_real_time_factor:=%g" % args.real_time_factor, "exit_when_done:=false", "port:=0",
         "web:=true", "web_port:=0"],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    browser = None
    try:
        url = ""
        deadline = time.time() + 180
        while not url and time.time() < deadline:
            time.sleep(1)
            url = subprocess.run(["rosparam", "get", "/warehouse_web/url"], env=env, capture_output=True,
                                 text=True).stdout.strip()
        if not url:
            print("web_bench: the page did not come up")
            return 1
        # Wait for the whole fleet on the page's state, then measure.
        import urllib.request
        while time.time() < deadline:
            state = json.load(urllib.request.urlopen(url + "api/state"))
            if len(state["vehicles"]) == args.vehicles and state["time_s"] > 5:
                break
            time.sleep(1)
        browser = Browser(time.time() + 60)
        browser.call("Page.navigate", url=url)
        while time.time() < deadline and not browser.evaluate("!!document.body && +document.body.dataset.frames > 2"):
            time.sleep(0.5)
        server = pids_of("warehouse_web_node")
        chromium = with_descendants(browser.process.pid)
        counts, sizes = [], []
        threads = [threading.Thread(target=client, args=(url.replace("http", "ws", 1) + "ws", args.seconds,
                                                           counts, sizes)) for _ in range(args.clients)]
        start_frames = int(browser.evaluate("document.body.dataset.frames"))
        start_wall, start_server, start_chromium = time.time(), cpu_seconds(server), cpu_seconds(chromium)
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        wall = time.time() - start_wall
        frames = int(browser.evaluate("document.body.dataset.frames")) - start_frames
        state = json.load(urllib.request.urlopen(url + "api/state"))
        rate = subprocess.run(["rosparam", "get", "/warehouse_web/rate_hz"], env=env, capture_output=True,
                              text=True).stdout.strip() or "5.0 (default)"
        print("web_bench: vehicles=%d clients=%d+1 page seconds=%.0f rate_hz=%s" % (
            len(state["vehicles"]), args.clients, wall, rate))
        print("  page rendered %.2f frames/s; each client received %s frames/s (a frame goes at most rate_hz times"
              " a second, when the state changed)" % (
            frames / wall, " ".join("%.2f" % c for c in counts)))
        print("  frame %.1f kB (mean), %.0f kB/s to each browser" % (
            sum(sizes) / max(1, len(sizes)) / 1000, sum(sizes) / max(1, len(sizes)) / 1000 * frames / wall))
        print("  warehouse_web_node cpu %.1f %% of a core; chromium (all its processes) %.1f %%" % (
            100 * (cpu_seconds(server) - start_server) / wall, 100 * (cpu_seconds(chromium) - start_chromium) / wall))
        return 0
    finally:
        if browser:
            browser.close()
        os.killpg(launch.pid, signal.SIGINT)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)


if __name__ == "__main__":
    sys.exit(main())
