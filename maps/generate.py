#!/usr/bin/env python3
"""Random warehouse halls for tests and benchmarks: `maps/generate.py --seed N --out DIR` writes
DIR/hall.mif and DIR/hall.mid (MapInfo MIF/MID, roles as in ARCHITECTURE.md) and DIR/orders/*.xml.

Deterministic per seed; Python 3 standard library only. Two kinds of hall:
- rack halls (most seeds): rows of racks with aisles of 1.8-5 m between a staging area along one
  wall, with truck doors in it and clutter on its floor (pallet stacks, pillars, partitions), and a
  cross aisle along the opposite wall, where the loading stations sit in alcoves or against the
  wall; a row of docks side by side along a side wall, in the open corridor or in alcoves;
- cross-docks (about one seed in five): an open floor with pillars and pallet stacks between two
  walls of doors, inbound (loading stations) and outbound (trucks) on both, docks along a side wall.
1-3 pallet types, 2-4 trucks, and orders of 1-3 stops per truck. The canonical layout is then
turned or mirrored (any of the eight symmetries of the rectangle), so no wall is special.

The same building blocks write the fixed sample halls (maps/make_samples.py).
"""
import argparse
import os
import random
import sys

def fmt(v):
    text = "%.3f" % v
    return text.rstrip("0").rstrip(".") if "." in text else text


class Hall:
    """A floorplan under construction: the room and its objects, with their MID role and name."""

    def __init__(self, width, height):
        self.width, self.height = width, height
        self.objects = []  # (role, name, kind, data): kinds Region, Rect, Ellipse, Pline, Point
        self.region("Room", "Hall", [(0, 0), (width, 0), (width, height), (0, height), (0, 0)])

    def region(self, role, name, points):
        self.objects.append((role, name, "Region", list(points)))

    def rect(self, role, name, x0, y0, x1, y1):
        if x1 - x0 > 1e-6 and y1 - y0 > 1e-6:
            self.objects.append((role, name, "Rect", [(x0, y0), (x1, y1)]))

    def ellipse(self, role, name, x0, y0, x1, y1):
        self.objects.append((role, name, "Ellipse", [(x0, y0), (x1, y1)]))

    def pline(self, role, name, points):
        self.objects.append((role, name, "Pline", list(points)))

    def point(self, role, name, x, y):
        self.objects.append((role, name, "Point", [(x, y)]))

    def stations(self, role):
        return [(name, data[0]) for r, name, kind, data in self.objects if r == role and kind == "Point"]

    def transformed(self, symmetry):
        """The hall under one of the eight symmetries of its rectangle (0 is the identity; 4-7 swap the axes)."""
        w, h = self.width, self.height
        swap = symmetry >= 4
        out = Hall(h if swap else w, w if swap else h)
        out.objects = []

        def move(p):
            x, y = p
            if symmetry & 1:
                x = w - x
            if symmetry & 2:
                y = h - y
            return (y, x) if swap else (x, y)

        for role, name, kind, data in self.objects:
            points = [move(p) for p in data]
            if kind in ("Rect", "Ellipse"):
                (xa, ya), (xb, yb) = points
                points = [(min(xa, xb), min(ya, yb)), (max(xa, xb), max(ya, yb))]
            out.objects.append((role, name, kind, points))
        return out

    def write(self, stem):
        mif = ["Version 300", 'Charset "Neutral"', 'Delimiter ","',
               'CoordSys NonEarth Units "m" Bounds (-1, -1) (%s, %s)' % (fmt(self.width + 1), fmt(self.height + 1)),
               "Columns 2", "  Role Char(16)", "  Name Char(32)", "Data", ""]
        mid = []
        for role, name, kind, data in self.objects:
            coords = lambda points: ["%s %s" % (fmt(x), fmt(y)) for x, y in points]
            if kind == "Region":
                mif += ["Region 1", "  %d" % len(data)] + coords(data) + ["    Brush (1,0,16777215)"]
            elif kind in ("Rect", "Ellipse"):
                mif += ["%s %s" % (kind, " ".join(coords(data))), "    Pen (1,2,0)", "    Brush (2,8421504,16777215)"]
            elif kind == "Pline":
                mif += ["Pline %d" % len(data)] + coords(data) + ["    Pen (1,2,0)"]
            else:
                mif += ["Point %s" % coords(data)[0], "    Symbol (35,0,12)"]
            mid.append('"%s","%s"' % (role, name))
        with open(stem + ".mif", "w") as f:
            f.write("\n".join(mif) + "\n")
        with open(stem + ".mid", "w") as f:
            f.write("\n".join(mid) + "\n")


def band_with_gaps(lo, hi, gaps, make):
    """Calls make(a, b) for the parts of [lo, hi] outside the (start, end) gaps."""
    pos = lo
    for a, b in sorted(gaps):
        if a > pos:
            make(pos, a)
        pos = max(pos, b)
    if hi > pos:
        make(pos, hi)


def truck_doors(hall, xs, band, names, wall_gap):
    """Outbound doors along the bottom wall: a wall band `band` thick with a 3 m recess per truck, each truck
    wall_gap off the wall."""
    hall_w = hall.width
    band_with_gaps(0, hall_w, [(x - 1.5, x + 1.5) for x in xs],
                   lambda a, b: hall.rect("Wall", "wall", a, 0, b, band))
    for x, name in zip(xs, names):
        hall.point("Unloading", name, x, wall_gap)


def alcoves(hall, centres, y0, depth, width, role, names, inset):
    """Alcoves cut into a wall band above y0 (depth deep, the band runs to the hall's top), a station in each."""
    top = hall.height
    band_with_gaps(0, hall.width, [(c - width / 2, c + width / 2) for c in centres],
                   lambda a, b: hall.rect("Obstacle", "wall rack", a, y0, b, top))
    for c, name in zip(centres, names):
        hall.rect("Obstacle", "alcove back", c - width / 2, y0 + depth, c + width / 2, top)
        hall.point(role, name, c, y0 + inset)


def dock_row(hall, corridor, y_from, pitch, count, spur, in_alcoves):
    """Docks side by side along the left wall: in the corridor `corridor` wide, `spur` metres off its lane
    (which runs down its middle), or in alcoves of a wall band that wide."""
    names = ["Dock-%d" % (k + 1) for k in range(count)]
    ys = [y_from + k * pitch for k in range(count)]
    if in_alcoves:
        # The band is the left part of the corridor; alcoves 1.6 m wide, a dock 1.2 m in.
        band = 2.4
        band_with_gaps(y_from - 1.5, ys[-1] + 1.5, [(y - 0.8, y + 0.8) for y in ys],
                       lambda a, b: hall.rect("Obstacle", "wall rack", 0, a, band, b))
        for y, name in zip(ys, names):
            hall.rect("Obstacle", "alcove back", 0, y - 0.8, 0.3, y + 0.8)
            hall.point("Dock", name, band - 1.2, y)
    else:
        for y, name in zip(ys, names):
            hall.point("Dock", name, corridor / 2 - spur, y)
    return names


def clutter(hall, rng, box, count, gap, taken=()):
    """Pallet stacks, pillars and partitions in box (x0, y0, x1, y1), each at least gap from the others, from
    the taken boxes and from the box's edges, so that lanes pass between them."""
    placed = list(taken)
    first = len(placed)
    x0, y0, x1, y1 = box
    for attempt in range(60 * count):
        if len(placed) - first == count:
            break
        kind = rng.choice(["stack", "stack", "pillar", "partition"])
        if kind == "stack":
            w, h = rng.uniform(1.0, 2.6), rng.uniform(1.0, 2.6)
        elif kind == "pillar":
            w = h = rng.uniform(0.4, 0.8)
        else:
            length = rng.uniform(1.5, 4.0)
            w, h = (length, 0.1) if rng.random() < 0.5 else (0.1, length)
        if x1 - x0 - 2 * gap < w or y1 - y0 - 2 * gap < h:
            continue
        cx, cy = rng.uniform(x0 + gap + w / 2, x1 - gap - w / 2), rng.uniform(y0 + gap + h / 2, y1 - gap - h / 2)
        r = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
        if any(r[0] < q[2] + gap and q[0] < r[2] + gap and r[1] < q[3] + gap and q[1] < r[3] + gap for q in placed):
            continue
        placed.append(r)
        if kind == "stack":
            hall.rect("Obstacle", "pallet stack", *r)
        elif kind == "pillar":
            hall.ellipse("Obstacle", "pillar", *r)
        else:
            hall.pline("Wall", "partition", [(r[0], r[1]), (r[2], r[3])] if w > h else [(cx, r[1]), (cx, r[3])])
    return placed[first:]


def spread(rng, lo, hi, count, min_gap):
    """count positions in [lo, hi], at least min_gap apart (fewer if they do not fit)."""
    count = max(1, min(count, int((hi - lo) // min_gap) + 1))
    slack = (hi - lo) - (count - 1) * min_gap
    offsets = sorted(rng.uniform(0, slack) for _ in range(count))
    return [lo + o + k * min_gap for k, o in enumerate(offsets)]


def rack_hall(rng, width=None, height=None, aisles=None, rack_depth=None, corridor=None, docks=None,
              dock_pitch=None, dock_spur=None, dock_alcoves=None, staging=None, top_aisle=None, trucks=None,
              types=None, station_alcoves=None, clutter_count=None, pallet=False):
    """A hall of rack rows, in the canonical frame: staging along the bottom wall (y = 0) with the truck
    doors, racks above it, a cross aisle along the top wall with the loading stations, docks on the left."""
    W = width or round(rng.uniform(36, 60), 1)
    H = height or round(rng.uniform(26, 40), 1)
    hall = Hall(W, H)
    S = staging or rng.uniform(7.0, 12.0)  # staging area depth
    station_alcoves = rng.random() < 0.5 if station_alcoves is None else station_alcoves
    band = 2.6 if station_alcoves else 0.0  # top wall band with the stations' alcoves
    if top_aisle is None:
        top_aisle = rng.uniform(2.4, 4.0) if station_alcoves else rng.uniform(3.2, 4.0)
        # A station at the wall on a spur of its own off the aisle's lane: long enough for a loaded vehicle.
        top_aisle += PALLET_MORE if pallet and not station_alcoves else 0.0
    wall_gap = PALLET_WALL_GAP if pallet else WALL_GAP
    dock_alcoves = rng.random() < 0.3 if dock_alcoves is None else dock_alcoves
    dock_spur = dock_spur if dock_spur is not None else rng.uniform(0.85, 1.1) + (PALLET_MORE if pallet else 0.0)
    # The dock corridor: a vehicle turning at a dock keeps clear of the wall.
    if corridor is None:
        corridor = 2.4 + rng.uniform(2.4, 3.2) if dock_alcoves else max(2 * (dock_spur + wall_gap),
                                                                        rng.uniform(2.6, 3.6))
    depth = rack_depth or rng.uniform(1.0, 2.4)
    y_lo, y_hi = S, H - top_aisle - band
    # Racks from the dock corridor rightwards, a right corridor of at least 2.4 m left over.
    racks_x = []
    x = corridor
    while True:
        if x + depth > W - 2.4:
            break
        racks_x.append(x)
        x += depth + (aisles if aisles is not None else rng.uniform(1.8, 5.0))
    # A middle cross aisle through tall blocks.
    gaps = []
    if y_hi - y_lo > 16 and aisles is None:
        cross = rng.uniform(2.4, 3.6)
        mid = rng.uniform(y_lo + 6, y_hi - 6 - cross)
        gaps = [(mid, mid + cross)]
    k = 0
    for x in racks_x:
        def rack(a, b, x=x):
            nonlocal k
            k += 1
            hall.rect("Obstacle", "rack %d" % k, x, a, x + depth, b)
        band_with_gaps(y_lo, y_hi, gaps, rack)

    # Loading stations over rack centres (away from the aisles' junctions), in alcoves or at the wall.
    types = types or rng.randint(1, 3)
    names = ["Loading-%s" % chr(ord("A") + t) for t in range(types)]
    centres = [x + depth / 2 for x in racks_x]
    rng.shuffle(centres)
    picks = sorted(centres[:types]) if len(centres) >= types else spread(rng, corridor + 2, W - 4, types, 4.0)
    if station_alcoves:
        alcoves(hall, picks, H - band, band - 0.4, 1.8, "Loading", names, 1.0)
    else:
        for c, name in zip(picks, names):
            hall.point("Loading", name, c, H - max(0.7, wall_gap))

    # Docks along the left wall, 2.5 m clear of the corridor's junctions with the cross aisles: along the
    # longest stretch of it between them.
    pitch = dock_pitch or rng.uniform(2.2, 3.0)
    stretches = []
    band_with_gaps(y_lo, y_hi, gaps, lambda a, b: stretches.append((a, b)))
    a, b = max(stretches, key=lambda ab: ab[1] - ab[0])
    room = int((b - a - 5.0) // pitch) + 1
    count = docks or rng.randint(2, 6)
    count = max(1, min(count, room))
    dock_row(hall, corridor, a + 2.5, pitch, count, dock_spur, dock_alcoves)

    # Truck doors in the bottom wall, clutter on the staging floor between them and the racks.
    trucks = trucks or rng.randint(2, 4)
    xs = spread(rng, 3.0, W - 3.0, trucks, 5.0)
    truck_names = ["Truck-%d" % (t + 1) for t in range(len(xs))]
    truck_doors(hall, xs, 0.8, truck_names, wall_gap)
    count = rng.randint(1, 6) if clutter_count is None else clutter_count
    if count:
        clutter(hall, rng, (0.0, 0.8, W, S), count, 2.4)
    return hall, truck_names, names


def cross_dock(rng, width=None, height=None, docks=None, types=None, trucks=None, pillar_pitch=None,
               stacks=None, pallet=False):
    """A cross-dock in the canonical frame: doors along the bottom and the top wall, alternately inbound
    (loading stations) and outbound (trucks), an open floor with pillars and pallet stacks between them,
    docks along the left wall."""
    W = width or round(rng.uniform(30, 50), 1)
    H = height or round(rng.uniform(22, 34), 1)
    hall = Hall(W, H)
    types = types or rng.randint(1, 3)
    trucks = trucks or rng.randint(2, 4)
    wall_gap = PALLET_WALL_GAP if pallet else WALL_GAP
    corridor = 3.4 + (2 * PALLET_MORE if pallet else 0.0)
    doors = types + trucks
    xs = spread(rng, corridor + 3.0, W - 3.0, doors, 4.5)
    doors = len(xs)
    # Alternate along the two walls: even doors at the bottom, odd ones at the top.
    kinds = (["Loading"] * types + ["Unloading"] * trucks)[:doors]
    rng.shuffle(kinds)
    load_names, truck_names = [], []
    bottom, top = [], []
    for i, (x, kind) in enumerate(zip(xs, kinds)):
        if kind == "Loading":
            name = "Loading-%s" % chr(ord("A") + len(load_names))
            load_names.append(name)
        else:
            name = "Truck-%d" % (len(truck_names) + 1)
            truck_names.append(name)
        (bottom if i % 2 == 0 else top).append((x, kind, name))
    for wall, side in ((bottom, 0), (top, 1)):
        gaps = [(x - 1.5, x + 1.5) for x, _, _ in wall]
        y0, y1 = (0, 0.8) if side == 0 else (H - 0.8, H)
        band_with_gaps(0, W, gaps, lambda a, b, y0=y0, y1=y1: hall.rect("Wall", "wall", a, y0, b, y1))
        for x, kind, name in wall:
            hall.point(kind, name, x, wall_gap if side == 0 else H - wall_gap)
    # Pillars on a grid, pallet stacks between them, the doors' fronts kept clear: lanes branch there
    # otherwise, where a station right at the door leaves no room.
    pitch = pillar_pitch or rng.uniform(8.0, 12.0)
    pillars = []
    y = 4.5
    while y <= H - 4.5:
        x = corridor + pitch / 2
        while x < W - 2.0:
            pillars.append((x - 0.3, y - 0.3, x + 0.3, y + 0.3))
            hall.ellipse("Obstacle", "pillar", *pillars[-1])
            x += pitch
        y += pitch
    if stacks is None:
        stacks = rng.randint(0, 5)
    if stacks:
        clutter(hall, rng, (corridor + 1.0, 4.0, W - 1.0, H - 4.0), stacks, 2.6, pillars)
    pitch = rng.uniform(2.2, 3.0)
    count = docks or rng.randint(2, 6)
    count = max(1, min(count, int((H - 10.0) // pitch) + 1))
    dock_row(hall, corridor, 5.0, pitch, count, 0.95 + (PALLET_MORE if pallet else 0.0), False)
    return hall, truck_names, load_names


def random_orders(rng, trucks, types, max_pallets=16):
    """Per truck 1-3 stops of 1-3 pallet lines; at most max_pallets in all."""
    kinds = [name.rsplit("-", 1)[1] for name in types]
    orders = {}
    total = 0
    for truck in trucks:
        stops = []
        for _ in range(rng.randint(1, 3)):
            stop = {}
            for _ in range(rng.randint(1, min(3, len(kinds)))):
                kind = rng.choice(kinds)
                stop[kind] = stop.get(kind, 0) + rng.randint(1, 2)
            stops.append(stop)
        orders[truck] = stops
        total += sum(sum(s.values()) for s in stops)
    # Trim the largest stops until within the cap, never below one pallet per stop.
    while total > max_pallets:
        truck, index = max(((t, i) for t in orders for i in range(len(orders[t]))),
                           key=lambda ti: sum(orders[ti[0]][ti[1]].values()))
        stop = orders[truck][index]
        if sum(stop.values()) <= 1:
            break
        kind = max(stop, key=stop.get)
        stop[kind] -= 1
        if stop[kind] == 0:
            del stop[kind]
        total -= 1
    return orders


def write_orders(directory, orders, comment):
    os.makedirs(directory, exist_ok=True)
    for k, (truck, stops) in enumerate(sorted(orders.items())):
        lines = ['<?xml version="1.0"?>', "<!-- %s -->" % comment, '<truckOrder truck="%s">' % truck]
        for i, stop in enumerate(stops):
            lines.append('  <stop id="%d">' % (i + 1))
            for kind in sorted(stop):
                lines.append('    <pallet type="%s" quantity="%d"/>' % (kind, stop[kind]))
            lines.append("  </stop>")
        lines.append("</truckOrder>")
        with open(os.path.join(directory, "truck%d.xml" % (k + 1)), "w") as f:
            f.write("\n".join(lines) + "\n")


# m from the wall to a truck, or a loading station along a wall: room for the vehicle to turn there (0.6), or
# with --pallet for a vehicle carrying a 1.2 x 0.8 m pallet (its corners sweep 0.72 m round it).
WALL_GAP = 0.6
PALLET_WALL_GAP = 0.85
# m more for spurs (docks, stations at a wall) with --pallet: a loaded vehicle is 1.2 m long, not 0.762 m.
PALLET_MORE = 0.5


def generate(seed, pallet=False):
    """The hall, its trucks and stations, and its orders for one seed (the same hall with or without pallet,
    but for the stations along walls)."""
    rng = random.Random(seed)
    if rng.random() < 0.2:
        hall, trucks, types = cross_dock(rng, pallet=pallet)
    else:
        hall, trucks, types = rack_hall(rng, pallet=pallet)
    hall = hall.transformed(rng.randrange(8))
    return hall, random_orders(rng, trucks, types)


def main(argv):
    parser = argparse.ArgumentParser(description="Writes a random warehouse hall: DIR/hall.mif, DIR/hall.mid, "
                                                 "DIR/orders/*.xml")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", required=True, help="directory to write into (created if missing)")
    parser.add_argument("--pallet", action="store_true",
                        help="trucks and loading stations with room to turn a 1.2 x 0.8 m pallet (0.85 m off walls)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    hall, orders = generate(args.seed, args.pallet)
    hall.write(os.path.join(args.out, "hall"))
    orders_dir = os.path.join(args.out, "orders")
    if os.path.isdir(orders_dir):
        for name in os.listdir(orders_dir):
            if name.endswith(".xml"):
                os.remove(os.path.join(orders_dir, name))
    write_orders(orders_dir, orders, "maps/generate.py --seed %d" % args.seed)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
