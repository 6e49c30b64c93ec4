#!/usr/bin/env python3
"""A lifelong run through the ROS graph (tests/des_stream.test): truck orders keep arriving from order_stream while
the fleet runs, and the run ends at its duration.

- The fleet node's final lifelong_metrics and warehouse_status's status_lifelong count the same orders and the same
  throughput (both from the run's events, each in its own way).
- Every order order_stream sent was accepted, once; each is a visit at its truck in warehouse_status, in the order
  they were accepted, and the trucks load them one after another: all visits before the one loading have left, all
  after it wait, a visit that left has every pallet loaded, none is loaded twice.
- No loading-order violation, no collision, no deadlock.

Parameters (private): timeout_s (wall), duration_s (the run's).
"""
import time
import unittest

import rospy
import rostest
from warehouse_msgs.msg import AcceptedOrders, LifelongMetrics, Metrics, TruckVisit, WarehouseStatus


class StreamCheck(unittest.TestCase):
    def test_a_lifelong_run(self):
        deadline = time.time() + rospy.get_param("~timeout_s", 360.0)
        duration = rospy.get_param("~duration_s")
        fleet, status, metrics, accepted, states = [], [], [], [], []
        rospy.Subscriber("lifelong_metrics", LifelongMetrics, fleet.append)
        rospy.Subscriber("status_lifelong", LifelongMetrics, status.append)
        rospy.Subscriber("metrics", Metrics, metrics.append)
        rospy.Subscriber("accepted_orders", AcceptedOrders, accepted.append)
        rospy.Subscriber("warehouse_status", WarehouseStatus, states.append)
        while not (fleet and metrics) and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(fleet and metrics, "the fleet did not finish the run in time")
        while not (status and status[-1].final) and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(status and status[-1].final, "warehouse_status did not see the run's end")
        time.sleep(1.5)  # the last status after the last event
        f, s, m = fleet[-1], status[-1], metrics[-1]
        rospy.loginfo("stream_check: fleet %s", f)
        rospy.loginfo("stream_check: status %s", s)

        self.assertTrue(f.final)
        self.assertAlmostEqual(f.window_s, duration - f.warmup_s, delta=1.0)
        self.assertGreater(f.orders, 5, "too few orders arrived to judge a stream")
        self.assertGreater(f.throughput_per_h, 0.0)
        self.assertEqual(s.orders, f.orders)
        self.assertEqual(s.orders_open, f.orders_open)
        self.assertAlmostEqual(s.throughput_per_h, f.throughput_per_h, delta=0.02 * f.throughput_per_h)
        self.assertAlmostEqual(s.latency_mean_s, f.latency_mean_s, delta=0.02 * f.latency_mean_s + 1.0)
        self.assertAlmostEqual(s.latency_p95_s, f.latency_p95_s, delta=0.02 * f.latency_p95_s + 1.0)

        self.assertEqual(m.deadlocks, 0)
        self.assertEqual(m.collisions, 0)
        self.assertEqual(m.order_violations, 0)
        self.assertEqual(m.pallets_undeliverable, 0)

        sources = [o.source for o in accepted[-1].orders]
        self.assertGreater(len(sources), f.orders)  # those of the warm-up too
        self.assertEqual(len(set(sources)), len(sources), "an order accepted twice")
        self.assertTrue(all(src.startswith("stream:") for src in sources), sources)
        self.assertEqual(len(accepted[-1].accepted_s), len(sources))
        self.assertEqual(sorted(accepted[-1].accepted_s), list(accepted[-1].accepted_s))

        last = states[-1]
        visits = {t.name: t.visits for t in last.trucks}
        self.assertEqual(sum(len(v) for v in visits.values()), len(sources) + 2)  # and S1's two files
        delivered = 0
        for truck in last.trucks:
            kinds = [v.state for v in truck.visits]
            self.assertEqual(truck.visits[0].source, truck.name.replace("Truck-", "truck") + ".xml")
            # Gone, then at most one loading, then waiting: one after another.
            loading_at = next((k for k, state in enumerate(kinds) if state != TruckVisit.LEFT), len(kinds))
            self.assertTrue(all(state == TruckVisit.LEFT for state in kinds[:loading_at]), kinds)
            if loading_at < len(kinds):
                self.assertEqual(kinds[loading_at], TruckVisit.LOADING, kinds)
                self.assertTrue(all(state == TruckVisit.WAITING for state in kinds[loading_at + 1:]), kinds)
            for v in truck.visits:
                self.assertLessEqual(v.loaded, v.pallets)
                if v.state == TruckVisit.LEFT:
                    self.assertEqual(v.loaded + v.undeliverable, v.pallets, v)
                    self.assertGreaterEqual(v.left_s, v.announced_s)
                else:
                    self.assertEqual(v.left_s, -1.0)
                if v.state == TruckVisit.WAITING:
                    self.assertEqual(v.loaded, 0, v)
            self.assertEqual(len(set(truck.pallet_ids)), len(truck.pallet_ids), "a pallet loaded twice")
            self.assertEqual(sum(v.loaded for v in truck.visits), truck.loaded)
            delivered += truck.loaded
        self.assertEqual(delivered, m.pallets)


if __name__ == "__main__":
    rospy.init_node("stream_check")
    rostest.rosrun("warehouse_bringup", "stream_check", StreamCheck)
