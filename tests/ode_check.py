#!/usr/bin/env python3
"""Outcome check of a run in the ODE physics world: every pallet delivered, in loading order, with no
collision (ODE contacts) and no deadlock, not just that the processes ran.

Two independent witnesses: warehouse_status (`status_metrics`: the scheduler's and planner's events,
deadlocks, loading order) and the simulator itself (`/sim_pallet_events`: what the trucks counted;
`/collisions`: ODE contacts). Their loading sequences must agree.

Parameters (private): pallets (expected count), timeout_s (wall), and optionally kills_param, kills (see
kill_node.assert_kills).
"""
import time
import unittest

import rospy
import rostest
from kill_node import assert_kills
from warehouse_msgs.msg import CollisionEvent, Metrics, PalletEvent


class OdeCheck(unittest.TestCase):
    def test_every_pallet_delivered_in_order_without_collision(self):
        expected = rospy.get_param("~pallets")
        deadline = time.time() + rospy.get_param("~timeout_s", 1200.0)
        metrics, delivered, collisions = [], {}, []

        def on_event(event):
            if event.kind == PalletEvent.DELIVERED:
                delivered.setdefault(event.truck or event.station, []).append(event.pallet_type)

        rospy.Subscriber("status_metrics", Metrics, metrics.append)
        rospy.Subscriber("sim_pallet_events", PalletEvent, on_event)
        rospy.Subscriber("collisions", CollisionEvent, collisions.append)
        start = time.time()
        # A run with a collision, a deadlock or a pallet out of order never completes: fail at once rather than
        # wait out the timeout (CI's time, and the failure then says what happened).
        def settled():
            return metrics and (metrics[-1].complete or metrics[-1].collisions or metrics[-1].deadlocks or
                                metrics[-1].order_violations) or collisions

        while time.time() < deadline and not rospy.is_shutdown() and not settled():
            time.sleep(0.2)  # wall time
        self.assertEqual(collisions, [], "ODE contacts: %s" % collisions[:3])
        self.assertTrue(metrics and metrics[-1].complete, "the run did not complete in time: %s" %
                        (metrics[-1] if metrics else "no status_metrics"))
        time.sleep(1.0)  # the simulator's last events
        m = metrics[-1]
        rospy.loginfo("ode_check: %s; sim %.1f s in %.1f s wall; trucks counted %s; %d collisions",
                      " ".join(m.loading), m.time_s, time.time() - start, delivered, len(collisions))
        self.assertEqual(m.pallets, expected)
        self.assertEqual(m.deadlocks, 0)
        self.assertEqual(m.order_violations, 0)
        self.assertEqual(m.collisions, 0)
        self.assertEqual(sum(len(v) for v in delivered.values()), expected, "the trucks counted %s" % delivered)
        scheduler_view = {}
        for line in m.loading:
            # Table II notation: the last pallet loaded first, stops separated by '-'.
            truck, sequence = line.split(": ")
            scheduler_view[truck] = list(reversed(sequence.replace("-", "")))
        self.assertEqual(delivered, scheduler_view, "the trucks' own count differs from the scheduler's")
        assert_kills(self)


if __name__ == "__main__":
    rospy.init_node("ode_check")
    rostest.rosrun("warehouse_bringup", "ode_check", OdeCheck)
