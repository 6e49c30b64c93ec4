#!/usr/bin/env python3
"""Receives the latched graph of graph_publisher.py and checks every field."""
import unittest

import rospy
import rostest
from warehouse_msgs.msg import GraphNode, WarehouseGraph


class MsgsRoundtripTest(unittest.TestCase):
    def test_graph_arrives_intact(self):
        graph = rospy.wait_for_message("warehouse_graph", WarehouseGraph, timeout=30.0)
        self.assertEqual(graph.map_name, "roundtrip")
        self.assertEqual([n.name for n in graph.nodes], ["Dock-1", "Loading-A"])
        self.assertEqual(graph.nodes[1].kind, GraphNode.LOADING)
        self.assertEqual(graph.nodes[1].pallet_type, "A")
        arc = graph.arcs[0]
        self.assertEqual((arc.from_, arc.to, arc.capacity, arc.oneway), (0, 1, 3, False))
        self.assertAlmostEqual(arc.length, 5.0)
        self.assertAlmostEqual(arc.points[1].y, 4.0)


if __name__ == "__main__":
    rospy.init_node("msgs_roundtrip_test")
    rostest.rosrun("warehouse_bringup", "msgs_roundtrip", MsgsRoundtripTest)
