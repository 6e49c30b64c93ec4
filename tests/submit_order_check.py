#!/usr/bin/env python3
"""Truck orders submitted while S1 runs (mission_planner's submit_order service and orders topic): bad ones are
refused with their reason and change nothing; a good one is delivered with the rest, in its loading order, after
what its truck had to load already, also across a planner killed and started again after it was accepted.

Parameters (private): at_s (simulated s to submit at), timeout_s (wall), pallets (expected in all, the
submitted order's included), loading_re (a regular expression Truck-2's loading sequence must match),
kills_param, kills (as scenario_check's).
"""
import os
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
from kill_node import assert_kills
from warehouse_msgs.msg import AcceptedOrders, Metrics, OrderResult, TruckOrder
from warehouse_msgs.srv import SubmitOrder

# Truck-2 gets a second order: stop 2 (loaded first) an A, stop 1 a B.
GOOD = """<?xml version="1.0"?>
<truckOrder truck="Truck-2">
  <stop id="1"><pallet type="B" quantity="1"/></stop>
  <stop id="2"><pallet type="A" quantity="1"/></stop>
</truckOrder>
"""
BAD_TYPE = """<truckOrder truck="Truck-2">
  <stop id="1">
    <pallet type="Z" quantity="1"/>
  </stop>
</truckOrder>"""
BAD_TRUCK = """<truckOrder truck="Truck-7"><stop id="1"><pallet type="A" quantity="1"/></stop></truckOrder>"""


class SubmitOrderCheck(unittest.TestCase):
    def test_orders_submitted_while_running(self):
        deadline = time.time() + rospy.get_param("~timeout_s", 240.0)
        metrics, accepted, results = [], [], []
        rospy.Subscriber("metrics", Metrics, metrics.append)
        rospy.Subscriber("accepted_orders", AcceptedOrders, accepted.append)
        rospy.Subscriber("order_results", OrderResult, results.append)
        orders = rospy.Publisher("orders", TruckOrder, queue_size=4)
        rospy.wait_for_service("submit_order", timeout=60.0)
        submit = rospy.ServiceProxy("submit_order", SubmitOrder)
        at = rospy.get_param("~at_s", 100.0)
        while rospy.Time.now().to_sec() < at and time.time() < deadline:
            time.sleep(0.01)
        self.assertGreaterEqual(rospy.Time.now().to_sec(), at, "simulated time did not reach the submission")
        bad = submit(TruckOrder(source="late_bad.xml", xml=BAD_TYPE))
        self.assertFalse(bad.accepted)
        self.assertIn("late_bad.xml:3: pallet type Z has no Loading station", bad.reason)
        self.assertEqual(list(bad.mission_ids), [])
        # The same through the topic, answered on order_results.
        while orders.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.01)
        orders.publish(TruckOrder(source="late_truck.xml", xml=BAD_TRUCK))
        while not results and time.time() < deadline:
            time.sleep(0.01)
        self.assertTrue(results, "no order_results for the order sent on the topic")
        self.assertFalse(results[0].accepted)
        self.assertIn("late_truck.xml:1: Truck-7 is not an Unloading station", results[0].reason)
        # A good order sent latched is refused: a planner started again would get it again. (A publisher of its own:
        # rospy shares one per topic, and latching would make the first one's latched too.)
        orders.unregister()
        latched = rospy.Publisher("orders", TruckOrder, queue_size=4, latch=True)
        latched.publish(TruckOrder(source="late_latched.xml", xml=GOOD))
        while len(results) < 2 and time.time() < deadline:
            time.sleep(0.01)
        self.assertEqual(len(results), 2, "no order_results for the latched order")
        self.assertFalse(results[1].accepted)
        self.assertIn("late_latched.xml: refused: sent latched", results[1].reason)
        # The good one from the command line, as a user would: rosrun mission_planner submit_order FILE.
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "late_good.xml")
            with open(path, "w") as f:
                f.write(GOOD)
            cli = subprocess.run(["rosrun", "mission_planner", "submit_order", path], capture_output=True,
                                 text=True, timeout=60)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertIn("late_good.xml: accepted, missions 12 13", cli.stdout)  # numbered on from S1's 12
        while not (accepted and accepted[-1].orders) and time.time() < deadline:
            time.sleep(0.01)
        self.assertEqual([o.source for o in accepted[-1].orders], ["late_good.xml"], "refused orders are not kept")
        while not metrics and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(metrics, "no metrics: the run did not finish in time")
        m = metrics[-1]
        rospy.loginfo("submit_order_check: %s", m)
        self.assertEqual(m.pallets, rospy.get_param("~pallets"))
        self.assertEqual(m.pallets_ordered, rospy.get_param("~pallets"))
        self.assertEqual(m.deadlocks, 0)
        self.assertEqual(m.collisions, 0)
        self.assertEqual(m.order_violations, 0)
        self.assertTrue(m.complete)
        truck2 = [line for line in m.loading if line.startswith("Truck-2: ")]
        self.assertEqual(len(truck2), 1, m.loading)
        self.assertRegex(truck2[0], rospy.get_param("~loading_re"))
        assert_kills(self)


if __name__ == "__main__":
    rospy.init_node("submit_order_check")
    rostest.rosrun("warehouse_bringup", "submit_order_check", SubmitOrderCheck)
