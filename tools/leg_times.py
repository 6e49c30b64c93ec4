#!/usr/bin/env python3
"""Where two sets of runs spend their driving time, arc by arc: `tools/leg_times.py A.bag... -- B.bag...`.

Reads each bag's /vehicle_states (recorded with `warehouse.launch record:=true`, sim:=ode or sim:=des) and times every
node-to-node traversal of a vehicle: from the state in which it reports one node (last_node) to the first in which it
reports the next, counting the seconds it is MOVING (a lift at the station it leaves is left out). Traversals with a
wait on the supervisor or idle time in them do not count, so what is compared is how long the vehicles take to
drive each arc, not whom they wait for. Prints, per arc, its
length and the mean seconds in A and B (with how many traversals each), and the same summed over the arcs into a
station (the precise stop), out of one, and all others, each arc weighed by how often A drives it. Use: ODE bags as
A, warehousim bags (sim:=des des_params:=... motion_file:=...) as B, to find where the discrete model is late or
early against the physical one.
"""
import collections
import sys

MOVING, LIFTING = 1, 3


def traversals(path):
    """{(from name, to name): (length, [moving seconds, ...])} of the traversals without a wait."""
    import rosbag  # Debian's python3-rosbag, on /usr/bin/python3's path

    names, lengths, times = {}, {}, collections.defaultdict(list)
    since = {}  # vehicle -> [node, moving seconds, no wait so far, state, last stamp]
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/warehouse_graph", "/vehicle_states"]):
            if topic == "/warehouse_graph":
                names = {n.id: n.name or "n%d" % n.id for n in msg.nodes}
                for a in msg.arcs:
                    lengths[(a.from_, a.to)] = lengths[(a.to, a.from_)] = a.length
                continue
            for s in msg.vehicles:
                t = s.header.stamp.to_sec()
                before = since.get(s.vehicle)
                if before is None:
                    since[s.vehicle] = [s.last_node, 0.0, False, s.state, t]  # the first traversal from the start
                    continue
                if before[3] == MOVING:
                    before[1] += t - before[4]
                elif before[3] != LIFTING and t > before[4]:
                    before[2] = False  # it waited or stood idle in this traversal
                if s.last_node != before[0]:
                    if before[2]:
                        times[(before[0], s.last_node)].append(before[1])
                    before[:3] = [s.last_node, 0.0, True]
                before[3:] = [s.state, t]
    return {(names.get(a, a), names.get(b, b)): (lengths.get((a, b), float("nan")), seconds)
            for (a, b), seconds in times.items()}


def gather(paths):
    arcs = collections.defaultdict(lambda: [float("nan"), []])
    for path in paths:
        for key, (length, seconds) in traversals(path).items():
            arcs[key][0] = length
            arcs[key][1].extend(seconds)
    return arcs


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def main():
    if "--" not in sys.argv[1:]:
        sys.exit(__doc__)
    cut = sys.argv.index("--")
    a, b = gather(sys.argv[1:cut]), gather(sys.argv[cut + 1:])
    runs_a = max(1, cut - 1)
    kinds = collections.defaultdict(lambda: [0.0, 0.0])
    print("%-12s %-12s %7s %10s %10s %7s" % ("from", "to", "length", "A s (n)", "B s (n)", "A - B"))
    for key in sorted(set(a) & set(b)):
        length, xa = a[key]
        xb = b[key][1]
        if not xa or not xb:
            continue
        ma, mb = mean(xa), mean(xb)
        print("%-12s %-12s %6.2fm %6.1f (%d) %6.1f (%d) %+6.1f" % (key[0], key[1], length, ma, len(xa), mb, len(xb),
                                                                   ma - mb))
        kind = "into a station" if not key[1].startswith("n") else \
            "out of a station" if not key[0].startswith("n") else "other arcs"
        weight = len(xa) / runs_a
        kinds[kind][0] += weight * ma
        kinds[kind][1] += weight * mb
    for kind, (sa, sb) in sorted(kinds.items()):
        print("%s, per run of A: A %.0f s, B %.0f s (%+.0f s)" % (kind, sa, sb, sa - sb))


if __name__ == "__main__":
    main()
