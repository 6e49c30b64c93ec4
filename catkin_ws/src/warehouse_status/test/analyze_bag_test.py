#!/usr/bin/env python3
"""analyze_bag on a real recorded run: the figures and loading sequences given as parameters (the same
as bag_replay.test's), agreement with the live figures the bag holds, the three PNGs; and the
analysis's own event rules (duplicates and out-of-order events ignored) on hand-made messages.

Parameters (private): bag, and pallets, pallets_ordered, distance_m, time_s, idle_pct, waiting_pct,
lb_s, deadlocks, collisions, order_violations, loading as in bag_check.py.
"""
import os
import subprocess
import tempfile
import unittest

import rospy
import rostest
from warehouse_msgs.msg import (GraphArc, GraphNode, Mission, MissionList, PalletEvent, VehicleState,
                                VehicleStateArray, WarehouseGraph)

from warehouse_status.bag_analysis import DELIVERED, PICKED, RunAnalysis, metrics_line, read_bag

FIELDS = [("distance_m", 1), ("time_s", 1), ("idle_pct", 2), ("waiting_pct", 2), ("lb_s", 1)]
COUNTS = ["pallets", "pallets_ordered", "deadlocks", "collisions", "order_violations"]


def small_graph():
    """Dock-1(0) --2-- Loading-A(1) --3-- Truck-1(2)."""
    g = WarehouseGraph(vehicle_length=0.762, vehicle_width=0.635, vehicle_speed=0.5, vehicle_yaw_rate=1.0,
                       vehicle_turn_threshold=0.05, lift_up_s=2.0, lift_down_s=2.0)
    g.map_name = "/maps/small.mif"
    for i, (x, kind, name, pallet) in enumerate([(0, 3, "Dock-1", ""), (2, 1, "Loading-A", "A"),
                                                  (5, 2, "Truck-1", "")]):
        g.nodes.append(GraphNode(id=i, x=x, y=0, kind=kind, name=name, pallet_type=pallet))
    g.arcs.append(GraphArc(id=0, from_=0, to=1, length=2.0, capacity=1))
    g.arcs.append(GraphArc(id=1, from_=1, to=2, length=3.0, capacity=1))
    return g


def states(time, node, idle_s=0.0):
    message = VehicleStateArray()
    message.header.stamp = rospy.Time.from_sec(time)
    message.vehicles.append(VehicleState(vehicle="agv_1", last_node=node, idle_s=idle_s))
    return message


def event(kind, mission, time):
    message = PalletEvent(kind=kind, mission_id=mission, vehicle="agv_1")
    message.header.stamp = rospy.Time.from_sec(time)
    return message


class AnalyzeBagTest(unittest.TestCase):
    def expected(self, field):
        return rospy.get_param("~" + field)

    def test_rules_on_hand_made_events(self):
        run = RunAnalysis()
        run.apply("/warehouse_graph", small_graph())
        run.apply("/warehouse_status/missions",
                  MissionList(missions=[Mission(id=0, pallet_type="A", output_station="Truck-1", stop=1)]))
        run.apply("/vehicle_states", states(0.0, 0))
        run.apply("/vehicle_states", states(4.0, 1))
        run.apply("/vehicle_states", states(3.0, 0))  # out of order: ignored
        run.apply("/pallet_events", event(PICKED, 0, 5.0))
        run.apply("/vehicle_states", states(10.0, 2, idle_s=1.0))
        run.apply("/pallet_events", event(DELIVERED, 0, 10.0))
        run.apply("/pallet_events", event(DELIVERED, 0, 11.0))  # duplicate: ignored
        run.apply("/pallet_events", event(PICKED, 0, 4.0))  # out of order: ignored
        self.assertEqual(run.rejected, 3)
        m = run.metrics()
        self.assertEqual(m["pallets"], 1)
        self.assertEqual(m["pallets_ordered"], 1)
        self.assertAlmostEqual(m["distance_m"], 5.0)
        self.assertAlmostEqual(m["time_s"], 10.0)
        self.assertAlmostEqual(m["idle_pct"], 10.0)
        # One vehicle, one mission: 2 m from the dock and 3 m loaded at 0.5 m/s, lifting 2 + 2 s.
        self.assertAlmostEqual(m["lb_s"], 14.0)
        self.assertEqual(run.loading_sequences(), {"Truck-1": "A"})
        self.assertTrue(metrics_line(m).startswith("distance_m=5.0 time_s=10.0 pallets=1 idle_pct=10.00"))

    def test_the_lower_bound_takes_the_graphs_motion_and_refuses_a_graph_without_it(self):
        slow = small_graph()
        slow.vehicle_speed, slow.lift_up_s = 0.25, 3.0
        run = RunAnalysis()
        run.apply("/warehouse_graph", slow)
        self.assertEqual((run.speed, run.lift_up_s, run.lift_down_s), (0.25, 3.0, 2.0))
        slow.vehicle_speed = 0.0
        with self.assertRaisesRegex(ValueError, "vehicle_speed 0.0"):
            RunAnalysis().apply("/warehouse_graph", slow)

    def test_no_progress_with_missions_left_is_one_deadlock_per_episode(self):
        run = RunAnalysis(deadlock_timeout_s=100.0)
        run.apply("/warehouse_graph", small_graph())
        run.apply("/warehouse_status/missions",
                  MissionList(missions=[Mission(id=0, pallet_type="A", output_station="Truck-1", stop=1)]))
        for time in (0.0, 90.0, 101.0, 150.0):
            run.apply("/vehicle_states", states(time, 0))
        self.assertEqual(run.metrics()["deadlocks"], 1)
        run.apply("/vehicle_states", states(160.0, 1))  # it moves again
        run.apply("/vehicle_states", states(261.0, 1))
        self.assertEqual(run.metrics()["deadlocks"], 2)
        self.assertFalse(run.metrics()["complete"])

    def test_recorded_run_gives_its_figures(self):
        run = read_bag(self.expected("bag"))
        m = run.metrics()
        for field in COUNTS:
            self.assertEqual(m[field], self.expected(field), field)
        for field, decimals in FIELDS:
            self.assertAlmostEqual(m[field], self.expected(field), delta=0.51 * 10 ** -decimals, msg=field)
        loading = dict(item.split(":") for item in self.expected("loading").split())
        self.assertEqual(run.loading_sequences(), loading)
        self.assertTrue(m["complete"])
        self.assertEqual(run.rejected, 0)

    def test_script_agrees_with_the_live_report_and_draws_three_pngs(self):
        with tempfile.TemporaryDirectory() as out:
            result = subprocess.run(["rosrun", "warehouse_status", "analyze_bag", self.expected("bag"), "--png-dir", out],
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                                    timeout=120)
            self.assertEqual(result.returncode, 0, result.stdout)
            self.assertIn("live status_metrics: equal", result.stdout)
            for name in ("gantt.png", "trajectories.png", "trucks.png"):
                with open(os.path.join(out, name), "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)

    def test_unreadable_bag_is_an_error_naming_the_file(self):
        with tempfile.NamedTemporaryFile(suffix=".bag") as bogus:
            bogus.write(b"not a bag")
            bogus.flush()
            result = subprocess.run(["rosrun", "warehouse_status", "analyze_bag", bogus.name], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
        self.assertEqual(result.returncode, 1)
        self.assertIn(bogus.name, result.stdout)


if __name__ == "__main__":
    rospy.init_node("analyze_bag_test")
    rostest.rosrun("warehouse_status", "analyze_bag_test", AnalyzeBagTest)
