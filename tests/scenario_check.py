#!/usr/bin/env python3
"""Scenario outcome check: waits for the run's Metrics and asserts the outcomes, not that a process ran.

Parameters (private): pallets (expected count delivered), undeliverable (expected count reported, 0 unless
vehicles break down), timeout_s (wall), and optionally batch_args: the
arguments of a batch run (`rosrun warehousim warehousim ...`) that must give the same figures, in
one process without ROS or sockets, as this run through the ROS graph and the GoTo TCP interface;
and hostile_param, hostile_attempts: a hostile client's list of answers (tests/hostile_vehicle.py),
which must hold that many, every one a REFUSED for a failed authentication; and kills_param, kills: the
list of a tests/kill_node.py, which must hold that many kills (a crash test that crashed nothing proves nothing).
"""
import json
import os
import shlex
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
from kill_node import assert_kills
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
        undeliverable = rospy.get_param("~undeliverable", 0)
        self.assertEqual(m.pallets, expected)
        self.assertEqual(m.pallets_undeliverable, undeliverable)
        self.assertEqual(m.pallets_ordered, expected + undeliverable)
        self.assertEqual(m.deadlocks, 0)
        self.assertEqual(m.collisions, 0)
        self.assertEqual(m.order_violations, 0)
        self.assertTrue(m.complete)
        self.assertGreaterEqual(m.time_s, m.lb_s)
        self.assertGreaterEqual(m.time_s, m.lb_tight_s)
        batch_args = rospy.get_param("~batch_args", "")
        if batch_args:
            self.assert_same_as_batch(m, shlex.split(batch_args))
        assert_kills(self)
        hostile_param = rospy.get_param("~hostile_param", "")
        if hostile_param:
            self.assert_hostile_refused(hostile_param, rospy.get_param("~hostile_attempts"))

    def assert_hostile_refused(self, param, attempts):
        deadline = time.time() + 30.0
        outcomes = []
        while time.time() < deadline and len(outcomes) < attempts:
            outcomes = rospy.get_param(param, [])
            time.sleep(0.1)
        rospy.loginfo("scenario_check: the hostile client's answers: %s", outcomes)
        self.assertEqual(len(outcomes), attempts, outcomes)
        for outcome in outcomes:
            self.assertTrue(outcome.startswith("0 REFUSED reason=authentication%20failed%20for%20vehicle%20agv_1"),
                            outcome)

    def assert_same_as_batch(self, m, args):
        # The batch run carries the load the running fleet carries (warehouse.launch's pallet, 1.2 x 0.8 by default).
        for name in ("load_length", "load_width"):
            args = args + ["--set", "%s=%s" % (name, rospy.get_param("/warehousim/" + name))]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "batch.json")
            subprocess.run(["rosrun", "warehousim", "warehousim"] + args + ["--json", out], check=True,
                           stdout=subprocess.DEVNULL, timeout=120)
            with open(out) as f:
                batch = json.load(f)[0]
        rospy.loginfo("scenario_check: ROS graph %s / batch %s", m, batch)
        self.assertEqual(m.pallets, batch["pallets"])
        # Same decisions, same instants: equal up to the printing of the numbers.
        self.assertAlmostEqual(m.distance_m, batch["distance_m"], delta=1e-3)
        self.assertAlmostEqual(m.time_s, batch["time_s"], delta=1e-3)
        self.assertAlmostEqual(m.idle_pct, batch["idle_pct"], delta=1e-3)
        self.assertAlmostEqual(m.waiting_pct, batch["waiting_pct"], delta=1e-3)
        self.assertAlmostEqual(m.lb_s, batch["lb_s"], delta=0.01)
        self.assertAlmostEqual(m.lb_tight_s, batch["lb_tight_s"], delta=0.01)
        self.assertEqual(sorted(m.loading), sorted("%s: %s" % kv for kv in batch["loading"].items()))


if __name__ == "__main__":
    rospy.init_node("scenario_check")
    rostest.rosrun("warehouse_bringup", "scenario_check", ScenarioCheck)
