#!/usr/bin/env python3
"""Writes maps/vmac2011.mif/.mid: our reconstruction of the 2011 VMAC warehouse (paper Fig. 1).

An unstructured 49 x 29 m hall: racks and clutter leave aisles of about 2.2 m, an open staging
area with loose obstacles, three loading stations, two trucks and four docks in their own
alcoves. Distances are calibrated to the paper's cost matrix C0 (Section V.B); the map test checks
it. Run it again after changing the layout: `maps/make_vmac2011.py maps/vmac2011`.
"""
import sys

HALL = (0.0, 0.0, 49.0, 29.0)

# Free space as rectangles (x0, y0, x1, y1); everything else inside the hall is racking.
# Aisle centre lines: left x=4.1, bottom y=5.1, main y=15.1, top y=21.3.
FREE = [
    (3.0, 4.0, 5.2, 22.4),     # left aisle; the docks sit in alcoves at its two ends
    (3.0, 14.0, 48.0, 16.2),   # main aisle, Truck-2 at its end
    (3.0, 4.0, 30.0, 6.2),     # bottom aisle
    (3.0, 20.2, 30.0, 22.4),   # top aisle
    (27.0, 14.0, 29.2, 22.4),  # connector, top aisle to main aisle
    (35.0, 14.0, 37.2, 27.3),  # dead-end aisle to Loading-A
    (41.0, 14.0, 43.2, 25.0),  # dead-end aisle to Truck-1
    (30.0, 1.0, 48.0, 11.0),   # staging area (open, cluttered)
    (33.0, 11.0, 35.2, 14.0),  # staging area to main aisle
    (0.4, 4.3, 3.0, 5.9),      # alcove Dock-1, left of the bottom corner
    (3.3, 1.4, 4.9, 4.0),      # alcove Dock-2, below the bottom corner
    (0.4, 20.5, 3.0, 22.1),    # alcove Dock-3, left of the top corner
    (3.3, 22.4, 4.9, 25.0),    # alcove Dock-4, above the top corner
    (30.2, 12.2, 31.8, 14.0),  # alcove Loading-C, off the main aisle; 0.8 m deep behind the station (a EUR pallet turns)
    (19.2, 22.4, 20.8, 25.0),  # alcove Loading-B, off the top aisle
]

# Loose clutter in the staging area: (kind, role, name, coordinates).
CLUTTER = [
    ("Rect", "Obstacle", "pallet stack", (36.0, 5.0, 38.0, 7.0)),
    ("Rect", "Obstacle", "pallet stack", (42.0, 3.0, 44.5, 5.0)),
    ("Ellipse", "Obstacle", "pillar", (45.2, 7.7, 45.8, 8.3)),
    ("Region", "Obstacle", "machine", [(39.5, 8.6), (41.5, 8.6), (41.5, 10.0), (40.5, 10.4), (39.5, 10.0)]),
    ("Pline", "Wall", "partition", [(30.0, 6.0), (32.5, 6.0)]),
]

STATIONS = [  # role, name, x, y
    ("Dock", "Dock-1", 1.4, 5.1),
    ("Dock", "Dock-2", 4.1, 2.4),
    ("Dock", "Dock-3", 1.4, 21.3),
    ("Dock", "Dock-4", 4.1, 24.0),
    ("Loading", "Loading-A", 36.1, 26.3),
    ("Loading", "Loading-B", 20.0, 24.0),
    ("Loading", "Loading-C", 31.0, 13.0),
    ("Unloading", "Truck-1", 42.1, 24.0),
    ("Unloading", "Truck-2", 47.0, 15.1),
]


def racks():
    """The hall minus FREE, as rectangles: grid cells between all FREE edges, merged along rows."""
    xs = sorted({HALL[0], HALL[2]} | {v for r in FREE for v in (r[0], r[2])})
    ys = sorted({HALL[1], HALL[3]} | {v for r in FREE for v in (r[1], r[3])})

    def free(cx, cy):
        return any(r[0] <= cx <= r[2] and r[1] <= cy <= r[3] for r in FREE)

    out = []
    for j in range(len(ys) - 1):
        cy = 0.5 * (ys[j] + ys[j + 1])
        start = None
        for i in range(len(xs) - 1):
            blocked = not free(0.5 * (xs[i] + xs[i + 1]), cy)
            if blocked and start is None:
                start = xs[i]
            if not blocked and start is not None:
                out.append((start, ys[j], xs[i], ys[j + 1]))
                start = None
        if start is not None:
            out.append((start, ys[j], xs[-1], ys[j + 1]))
    return out


def main(stem):
    mif, mid = [], []
    mif += ["Version 300", 'Charset "Neutral"', 'Delimiter ","',
            'CoordSys NonEarth Units "m" Bounds (-1, -1) (60, 40)',
            "Columns 2", "  Role Char(16)", "  Name Char(32)", "Data", ""]
    x0, y0, x1, y1 = HALL
    mif += ["Region 1", "  5", f"{x0} {y0}", f"{x1} {y0}", f"{x1} {y1}", f"{x0} {y1}", f"{x0} {y0}",
            "    Brush (1,0,16777215)"]
    mid.append('"Room","Hall"')
    for k, (a, b, c, d) in enumerate(racks()):
        mif += [f"Rect {a:g} {b:g} {c:g} {d:g}", "    Pen (1,2,0)", "    Brush (2,8421504,16777215)"]
        mid.append(f'"Obstacle","Rack {k + 1}"')
    for kind, role, name, coords in CLUTTER:
        if kind in ("Rect", "Ellipse"):
            mif.append(f"{kind} " + " ".join(f"{v:g}" for v in coords))
        elif kind == "Region":
            mif += ["Region 1", f"  {len(coords)}"] + [f"{x:g}, {y:g}" for x, y in coords]
        else:
            mif += [f"Pline {len(coords)}"] + [f"{x:g} {y:g}" for x, y in coords]
        mif.append("    Pen (1,2,0)")
        mid.append(f'"{role}","{name}"')
    for role, name, x, y in STATIONS:
        mif += [f"Point {x:g} {y:g}", '    Symbol (35,0,12)']
        mid.append(f'"{role}","{name}"')
    with open(stem + ".mif", "w") as f:
        f.write("\n".join(mif) + "\n")
    with open(stem + ".mid", "w") as f:
        f.write("\n".join(mid) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "maps/vmac2011")
