#!/usr/bin/env python3
"""The migration rules bring old bags to the messages as they are: a WarehouseGraph recorded before it carried the
footprint, and one recorded before it carried the vehicles' motion, both come out of `rosbag fix` with the rules of
migration_rules/ as the current message, with the defaults the rules promise and everything else kept."""
import glob
import os
import subprocess
import tempfile
import unittest

import rosbag
import rostest

HERE = os.path.dirname(os.path.abspath(__file__))
RULES = sorted(glob.glob(os.path.join(HERE, "..", "migration_rules", "*.bmr")))


def graphs(path):
    with rosbag.Bag(path) as bag:
        return [message for _, message, _ in bag.read_messages(topics=["/warehouse_graph"])]


class MigrationRulesTest(unittest.TestCase):
    def fixed(self, name):
        old = os.path.join(HERE, "data", name)
        new = os.path.join(tempfile.mkdtemp(prefix="migration_"), name)
        out = subprocess.run(["rosbag", "fix", old, new] + RULES, capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertIn("Bag migrated successfully", out.stdout)
        check = subprocess.run(["rosbag", "check", new], capture_output=True, text=True)
        self.assertIn("does not need any migrations", check.stdout, check.stdout + check.stderr)
        [graph] = graphs(new)
        self.assertGreater(len(graph.nodes), 10)
        self.assertGreater(len(graph.arcs), 10)
        return graph

    def expect_default_motion(self, graph):
        self.assertEqual((graph.vehicle_speed, graph.vehicle_yaw_rate, graph.vehicle_turn_threshold), (0.5, 1.0, 0.05))
        self.assertEqual((graph.lift_up_s, graph.lift_down_s), (2.0, 2.0))

    def test_a_graph_without_the_footprint_gets_the_table_i_vehicle_and_the_default_motion(self):
        graph = self.fixed("graph_without_footprint.bag")
        self.assertEqual((graph.vehicle_length, graph.vehicle_width), (0.762, 0.635))
        self.assertEqual((graph.load_length, graph.load_width), (0.0, 0.0))
        self.expect_default_motion(graph)

    def test_a_graph_without_the_motion_keeps_its_footprint_and_gets_the_default_motion(self):
        [before] = graphs(os.path.join(HERE, "data", "graph_without_motion.bag"))
        graph = self.fixed("graph_without_motion.bag")
        self.assertEqual((graph.vehicle_length, graph.load_length), (before.vehicle_length, before.load_length))
        self.assertEqual([(n.x, n.y, n.name) for n in graph.nodes], [(n.x, n.y, n.name) for n in before.nodes])
        self.expect_default_motion(graph)


if __name__ == "__main__":
    rostest.rosrun("warehouse_msgs", "migration_rules", MigrationRulesTest)
