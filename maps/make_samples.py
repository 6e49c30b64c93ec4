#!/usr/bin/env python3
"""Writes the two sample halls beside vmac2011 and large, with their orders, from generate.py's
building blocks with fixed options (deterministic: run it again after changing a layout):

- maps/dock_row.mif/.mid, orders/dock_row/: the hall of issue 15's "Why": a plain 48 x 30 m hall of
  rack rows with 4 m aisles and six docks 2 m apart along a wall, each 0.8 m off the lane (the case
  that once did not even start: its close lanes became one resource);
- maps/cross_dock.mif/.mid, orders/cross_dock/: a 40 x 28 m cross-dock with doors on two sides,
  inbound (loading stations) and outbound (trucks) on both, pillars and pallet stacks on the floor
  between them, and five docks along a side wall;
- maps/two_rooms.mif/.mid, orders/two_rooms/: issue 15's two rooms of 20 x 20 m joined by a 3 m
  corridor, loading stations along the top wall and four docks along the left wall of one, two
  trucks along the right wall of the other: the case for open-area roadmaps.

`maps/make_samples.py [MAPS_DIR [ORDERS_DIR]]` (defaults: maps, orders).
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generate  # noqa: E402 (beside this script)

DOCK_ROW_ORDERS = {  # three loading groups on Truck-1, one on Truck-2: 14 pallets
    "Truck-1": [{"A": 2, "B": 1}, {"C": 2}, {"A": 1, "B": 2}],
    "Truck-2": [{"A": 2, "B": 2, "C": 2}],
}
CROSS_DOCK_ORDERS = {  # 13 pallets over three trucks, whose doors face both ways
    "Truck-1": [{"A": 2, "B": 1}, {"B": 1}],
    "Truck-2": [{"A": 1, "B": 2}],
    "Truck-3": [{"A": 2}, {"B": 2}, {"A": 1, "B": 1}],
}


TWO_ROOMS_ORDERS = {  # 12 pallets, two stops per truck
    "Truck-1": [{"A": 2, "B": 2}, {"C": 2}],
    "Truck-2": [{"A": 1, "B": 2, "C": 1}, {"A": 2}],
}


def two_rooms():
    hall = generate.Hall(46.0, 20.0)
    # The wall between the rooms, with a 3 m corridor through it.
    hall.rect("Wall", "wall", 20.0, 0.0, 26.0, 8.5)
    hall.rect("Wall", "wall", 20.0, 11.5, 26.0, 20.0)
    types = ["Loading-%s" % t for t in "ABC"]
    for i, name in enumerate(types):
        hall.point("Loading", name, 4.0 + 6.0 * i, 19.3)
    for i in range(4):
        hall.point("Dock", "Dock-%d" % (i + 1), 0.7, 3.0 + 4.0 * i)
    trucks = ["Truck-1", "Truck-2"]
    hall.point("Unloading", "Truck-1", 45.3, 14.0)
    hall.point("Unloading", "Truck-2", 45.3, 6.0)
    return hall, trucks, types


def dock_row():
    # 4 m aisles everywhere, the dock corridor too. Its lane runs on the clearance grid's cell centres, 1.975 m
    # from the wall: docks 1.175 m from the wall are 0.8 m off it.
    hall, trucks, types = generate.rack_hall(random.Random(15), width=48.0, height=30.0, aisles=4.0, rack_depth=1.2,
                                             corridor=4.0, docks=6, dock_pitch=2.0, dock_spur=0.825, dock_alcoves=False,
                                             staging=4.0, top_aisle=4.0, trucks=2, types=3, station_alcoves=False,
                                             clutter_count=0)
    return hall, trucks, types


def cross_dock():
    return generate.cross_dock(random.Random(28), width=40.0, height=28.0, docks=5, types=2, trucks=3,
                               pillar_pitch=9.0, stacks=4)


def main(maps_dir, orders_dir):
    for name, make, orders in (("dock_row", dock_row, DOCK_ROW_ORDERS), ("cross_dock", cross_dock, CROSS_DOCK_ORDERS),
                               ("two_rooms", two_rooms, TWO_ROOMS_ORDERS)):
        hall, trucks, types = make()
        assert sorted(orders) == sorted(trucks), (name, trucks)
        hall.write(os.path.join(maps_dir, name))
        generate.write_orders(os.path.join(orders_dir, name), orders, "maps/make_samples.py: %s" % name)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "maps", sys.argv[2] if len(sys.argv) > 2 else "orders")
