#!/usr/bin/env python3
"""Bag round trip: warehouse_status, fed by `rosbag play --clock` of a recorded run, must come to the
run's figures, given as parameters (private): pallets, pallets_ordered, distance_m, time_s, idle_pct,
waiting_pct, lb_s, deadlocks, collisions, order_violations, loading (e.g. "Truck-1:BAACBB Truck-2:CBAAAC"),
report (the YAML the node writes at completion), timeout_s (wall).
The live figures recorded in the bag (played on recorded/status_metrics) must agree too.
"""
import os
import time
import unittest

import rospy
import rostest
import yaml
from warehouse_msgs.msg import Metrics, WarehouseStatus

FIELDS = [("distance_m", 1), ("time_s", 1), ("idle_pct", 2), ("waiting_pct", 2), ("lb_s", 1), ("lb_tight_s", 1)]
COUNTS = ["pallets", "pallets_ordered", "deadlocks", "collisions", "order_violations"]


class BagReplayCheck(unittest.TestCase):
    def setUp(self):
        self.metrics, self.status, self.recorded = [], [], []
        rospy.Subscriber("status_metrics", Metrics, self.metrics.append)
        rospy.Subscriber("warehouse_status", WarehouseStatus, self.status.append)
        rospy.Subscriber("recorded/status_metrics", Metrics, self.recorded.append)
        # A report left by an earlier run must not pass for this one's (the replay takes far longer
        # than this test takes to start).
        if os.path.exists(rospy.get_param("~report")):
            os.remove(rospy.get_param("~report"))

    def expect_figures(self, m, source):
        for field in COUNTS:
            self.assertEqual(getattr(m, field), rospy.get_param("~" + field), "%s: %s" % (source, field))
        for field, decimals in FIELDS:
            self.assertAlmostEqual(getattr(m, field), rospy.get_param("~" + field), delta=0.51 * 10 ** -decimals,
                                   msg="%s: %s" % (source, field))

    def test_replayed_run_gives_the_recorded_figures(self):
        deadline = time.time() + rospy.get_param("~timeout_s", 90.0)
        report = rospy.get_param("~report")
        expected = rospy.get_param("~pallets")
        while time.time() < deadline and not rospy.is_shutdown():
            if self.metrics and self.metrics[-1].complete and os.path.exists(report):
                break
            time.sleep(0.2)  # wall time: the bag plays faster than real time
        self.assertTrue(self.metrics, "no status_metrics from warehouse_status")
        m = self.metrics[-1]
        self.assertTrue(m.complete, "the run did not complete on replay: %d/%d pallets" % (m.pallets, expected))
        self.expect_figures(m, "status_metrics")
        self.assertTrue(self.recorded, "the bag's own live figures were not played")
        self.expect_figures(self.recorded[-1], "recorded status_metrics")

        loading = dict(item.split(":") for item in rospy.get_param("~loading").split())
        self.assertTrue(self.status)
        self.assertEqual({t.name: t.loading for t in self.status[-1].trucks if t.loading}, loading)
        self.assertEqual(self.status[-1].rejected_events, 0)
        self.assertEqual(len(self.status[-1].done_ids), expected)
        self.assertFalse(self.status[-1].pending_ids or self.status[-1].active_ids)

        with open(report) as f:
            written = yaml.safe_load(f)
        for field in COUNTS:
            self.assertEqual(written["metrics"][field], rospy.get_param("~" + field), "report: " + field)
        for field, _ in FIELDS:
            self.assertAlmostEqual(written["metrics"][field], rospy.get_param("~" + field), delta=1e-6,
                                   msg="report: " + field)
        self.assertEqual({truck: t["loading"] for truck, t in written["trucks"].items() if t["loading"]}, loading)


if __name__ == "__main__":
    rospy.init_node("bag_check")
    rostest.rosrun("warehouse_status", "bag_check", BagReplayCheck)
