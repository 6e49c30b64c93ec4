#!/usr/bin/env python3
"""Writes maps/large.mif/.mid: a generated 120 x 80 m warehouse for scale tests and benchmarks.

Rows of racks with 2.4 m aisles, two cross aisles, 24 docks in alcoves along the left wall,
12 loading stations (types A..L) in alcoves along the top wall, 8 trucks along the right wall,
and pillars in the cross aisles. Deterministic: `maps/make_large.py maps/large`.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from floorplan_mif import write_hall  # noqa: E402 (beside this script)

W, H = 120.0, 80.0
AISLE = 2.4
ALCOVE_W, ALCOVE_D = 1.6, 2.4


def main(stem):
    obstacles = []  # (kind, name, coords)
    stations = []   # (role, name, x, y)
    # Free frame: perimeter aisle 3.0 m inside the outer racks band.
    band = ALCOVE_D + 0.6
    x_lo, x_hi, y_lo, y_hi = band, W - band, band, H - band
    # Outer band of racking, with alcoves cut for the stations: build it from rectangles.
    def alcoves_along(axis_lo, axis_hi, count):
        step = (axis_hi - axis_lo) / count
        return [axis_lo + step * (k + 0.5) for k in range(count)]

    left = alcoves_along(y_lo + 2, y_hi - 2, 24)  # 3 m apart: each dock its own resource
    top = alcoves_along(x_lo + 4, x_hi - 4, 12)
    right = alcoves_along(y_lo + 4, y_hi - 4, 8)

    def band_with_gaps(lo, hi, centres, make):
        cuts = sorted((c - ALCOVE_W / 2, c + ALCOVE_W / 2) for c in centres)
        pos = lo
        for a, b in cuts:
            if a > pos:
                make(pos, a)
            pos = b
        if hi > pos:
            make(pos, hi)

    band_with_gaps(0, H, left, lambda a, b: obstacles.append(("Rect", "wall rack", (0, a, band, b))))
    for c in left:  # the alcove's back wall
        obstacles.append(("Rect", "alcove back", (0, c - ALCOVE_W / 2, 0.6, c + ALCOVE_W / 2)))
    band_with_gaps(band, W - band, top, lambda a, b: obstacles.append(("Rect", "wall rack", (a, H - band, b, H))))
    for c in top:
        obstacles.append(("Rect", "alcove back", (c - ALCOVE_W / 2, H - 0.6, c + ALCOVE_W / 2, H)))
    band_with_gaps(0, H, right, lambda a, b: obstacles.append(("Rect", "wall rack", (W - band, a, W, b))))
    for c in right:
        obstacles.append(("Rect", "alcove back", (W - 0.6, c - ALCOVE_W / 2, W, c + ALCOVE_W / 2)))
    obstacles.append(("Rect", "wall rack", (band, 0, W - band, band)))  # bottom band, no stations

    # Rack rows inside the frame: vertical racks between a bottom, a middle and a top cross aisle.
    inner_x0, inner_x1 = x_lo + AISLE + 1.0, x_hi - AISLE - 1.0
    cross = [(y_lo + AISLE + 0.5, 0.5 * H - AISLE / 2), (0.5 * H + AISLE / 2, y_hi - AISLE - 0.5)]
    rack_w = 1.2
    x = inner_x0
    k = 0
    while x + rack_w <= inner_x1:
        for (ya, yb) in cross:
            obstacles.append(("Rect", f"rack {k}", (x, ya, x + rack_w, yb)))
            k += 1
        x += rack_w + AISLE
    # Pillars in the middle cross aisle, between rack ends (clutter that lanes must avoid).
    for px in range(12, 110, 16):
        obstacles.append(("Ellipse", "pillar", (px + 0.1, 0.5 * H - 0.2, px + 0.5, 0.5 * H + 0.2)))

    for k, c in enumerate(left):
        stations.append(("Dock", f"Dock-{k + 1}", 1.5, c))
    for k, c in enumerate(top):
        t = chr(ord("A") + k)
        stations.append(("Loading", f"Loading-{t}", c, H - 1.5))
    for k, c in enumerate(right):
        stations.append(("Unloading", f"Truck-{k + 1}", W - 1.5, c))

    write_hall(stem, W, H, obstacles, stations)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "maps/large")
