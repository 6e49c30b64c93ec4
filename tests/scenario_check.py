#!/usr/bin/env python3
"""Scenario outcome check: waits for the run's Metrics and asserts the outcomes, not that a process ran.

Parameters (private): pallets (expected count), timeout_s (wall).
"""
import time
import unittest

import rospy
import rostest
from warehouse_msgs.msg import Metrics


class ScenarioCheck(unittest.TestCase):
    def test_every_pallet_delivered_in_order_without_incident(self):
        expected = rospy.get_param("~pallets")
        deadline = time.time() + rospy.get_param("~timeout_s", 240.0)
        received = []
        rospy.Subscriber("metrics", Metrics, received.append)
        while not received and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.1)  # wall time: the simulated clock runs much faster
        self.assertTrue(received, "no metrics: the run did not finish in time")
        m = received[-1]
        self.assertEqual(m.pallets, expected)
        self.assertEqual(m.pallets_ordered, expected)
        self.assertEqual(m.deadlocks, 0)
        self.assertEqual(m.collisions, 0)
        self.assertEqual(m.order_violations, 0)
        self.assertTrue(m.complete)
        self.assertGreaterEqual(m.time_s, m.lb_s)


if __name__ == "__main__":
    rospy.init_node("scenario_check")
    rostest.rosrun("warehouse_bringup", "scenario_check", ScenarioCheck)
