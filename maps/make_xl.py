#!/usr/bin/env python3
"""Writes maps/xl.mif/.mid: a generated 200 x 150 m warehouse for fleets of hundreds (issue "Lifelong operation at
scale").

- 584 docks: 64 in alcoves along the bottom wall, and five rows of two parking islands in the lower third, each
  island 80 m long with alcoves on both faces at a 3 m pitch (each dock its own resource);
- 30 loading stations (types A..Z, AA..AD) in alcoves along the top wall, 20 trucks along the right wall;
- the upper two thirds racked: vertical rack rows with 2.4 m aisles between two cross aisles, pillars in the
  middle cross aisle.
Deterministic: `maps/make_xl.py maps/xl`.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from floorplan_mif import write_hall  # noqa: E402 (beside this script)

W, H = 200.0, 150.0
AISLE = 2.4
ALCOVE_W, ALCOVE_D = 1.6, 2.4
BAND = ALCOVE_D + 0.6  # a wall band with alcoves: 2.4 deep, 0.6 back wall
PITCH = 3.0  # docks 3 m apart: each its own resource


def pallet_type(k):
    return chr(ord("A") + k) if k < 26 else "A" + chr(ord("A") + k - 26)


def main(stem):
    obstacles = []  # (kind, name, (x1, y1, x2, y2))
    stations = []   # (role, name, x, y)

    def rect(name, x1, y1, x2, y2):
        obstacles.append(("Rect", name, (x1, y1, x2, y2)))

    def run_with_gaps(lo, hi, centres, make):
        """make(a, b) for each stretch of [lo, hi] between the alcoves centred at centres."""
        pos = lo
        for c in sorted(centres):
            a, b = c - ALCOVE_W / 2, c + ALCOVE_W / 2
            if a > pos:
                make(pos, a)
            pos = b
        if hi > pos:
            make(pos, hi)

    def evenly(lo, hi, count):
        step = (hi - lo) / count
        return [lo + step * (k + 0.5) for k in range(count)]

    # The wall bands: docks along the bottom, loading stations along the top, trucks along the right.
    bottom = evenly(BAND + 2.0, W - BAND - 2.0, 64)
    top = evenly(BAND + 10.0, W - BAND - 10.0, 30)
    right = evenly(BAND + 70.0, H - BAND - 4.0, 20)
    run_with_gaps(BAND, W - BAND, bottom, lambda a, b: rect("wall rack", a, 0, b, BAND))
    for c in bottom:
        rect("alcove back", c - ALCOVE_W / 2, 0, c + ALCOVE_W / 2, 0.6)
    run_with_gaps(BAND, W - BAND, top, lambda a, b: rect("wall rack", a, H - BAND, b, H))
    for c in top:
        rect("alcove back", c - ALCOVE_W / 2, H - 0.6, c + ALCOVE_W / 2, H)
    run_with_gaps(0, H, right, lambda a, b: rect("wall rack", W - BAND, a, W, b))
    for c in right:
        rect("alcove back", W - 0.6, c - ALCOVE_W / 2, W, c + ALCOVE_W / 2)
    rect("wall rack", 0, 0, BAND, H)  # left wall, no stations
    for k, c in enumerate(bottom):
        stations.append(("Dock", f"Dock-{k + 1}", c, 1.5))
    for k, c in enumerate(top):
        stations.append(("Loading", f"Loading-{pallet_type(k)}", c, H - 1.5))
    for k, c in enumerate(right):
        stations.append(("Unloading", f"Truck-{k + 1}", W - 1.5, c))

    # Parking islands: 6 m tall (an alcove face below, a 1.2 m spine, an alcove face above), 80 m long, two per
    # row with a 20 m cross aisle between them, rows 10 m apart (4 m aisles).
    docks = len(bottom)
    island_x = [(12.0, 92.0), (108.0, 188.0)]
    for row in range(5):
        y0 = 8.0 + 10.0 * row
        for (x0, x1) in island_x:
            centres = [x0 + 1.5 + PITCH * k for k in range(int((x1 - x0 - 1.5) // PITCH))]
            rect("island spine", x0, y0 + ALCOVE_D, x1, y0 + ALCOVE_D + 1.2)
            run_with_gaps(x0, x1, centres, lambda a, b: rect("island", a, y0, b, y0 + ALCOVE_D))
            run_with_gaps(x0, x1, centres,
                          lambda a, b: rect("island", a, y0 + ALCOVE_D + 1.2, b, y0 + 2 * ALCOVE_D + 1.2))
            for c in centres:
                for y in (y0 + ALCOVE_D - 0.9, y0 + ALCOVE_D + 1.2 + 0.9):
                    docks += 1
                    stations.append(("Dock", f"Dock-{docks}", c, y))

    # Storage: vertical rack rows between a lower, a middle and an upper cross aisle.
    y_lo, y_hi = 62.0, H - BAND - AISLE - 1.0
    mid = 0.5 * (y_lo + y_hi)
    spans = [(y_lo + AISLE, mid - AISLE / 2), (mid + AISLE / 2, y_hi)]
    x, k = BAND + AISLE + 4.0, 0
    while x + 1.2 <= W - BAND - AISLE - 4.0:
        for (ya, yb) in spans:
            rect(f"rack {k}", x, ya, x + 1.2, yb)
            k += 1
        x += 1.2 + AISLE
    for px in range(14, 190, 16):
        obstacles.append(("Ellipse", "pillar", (px + 0.1, mid - 0.2, px + 0.5, mid + 0.2)))

    write_hall(stem, W, H, obstacles, stations)
    print(f"{stem}.mif: {W:g} x {H:g} m, {docks} docks, {len(top)} loading stations, {len(right)} trucks")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "maps/xl")
