#!/usr/bin/env python3
"""Node wiring: latched outputs, the get_graph service, and a clear fatal error on a broken map."""
import os
import subprocess
import tempfile
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import MarkerArray
from warehouse_msgs.msg import GraphNode, WarehouseGraph
from warehouse_msgs.srv import GetGraph


class MapProcessingNodeTest(unittest.TestCase):
    def test_graph_is_published_latched(self):
        graph = rospy.wait_for_message("warehouse_graph", WarehouseGraph, timeout=60.0)
        names = sorted(n.name for n in graph.nodes if n.kind != GraphNode.INTERSECTION)
        self.assertEqual(names, ["Dock-1", "Dock-2", "Dock-3", "Dock-4", "Loading-A", "Loading-B",
                                 "Loading-C", "Truck-1", "Truck-2"])
        self.assertEqual([n.id for n in graph.nodes], list(range(len(graph.nodes))))
        for arc in graph.arcs:
            self.assertGreaterEqual(arc.capacity, 1)
            self.assertGreater(arc.length, 0.0)
            self.assertGreaterEqual(len(arc.points), 2)
        # The vehicle spec the graph was built for and that every planner takes from it: the footprint (the
        # launch's defaults) and the motion this test set.
        self.assertEqual((graph.vehicle_length, graph.vehicle_width, graph.load_length), (0.762, 0.635, 0.0))
        self.assertEqual((graph.vehicle_speed, graph.vehicle_yaw_rate, graph.vehicle_turn_threshold), (0.417, 1.0, 0.6))
        self.assertEqual((graph.lift_up_s, graph.lift_down_s), (2.988, 2.993))

    def test_grid_and_markers(self):
        grid = rospy.wait_for_message("map", OccupancyGrid, timeout=60.0)
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertIn(0, grid.data)
        self.assertIn(100, grid.data)
        markers = rospy.wait_for_message("lane_markers", MarkerArray, timeout=60.0)
        self.assertTrue(any(m.ns == "lanes" for m in markers.markers))

    def test_get_graph_service_matches_topic(self):
        rospy.wait_for_service("get_graph", timeout=60.0)
        served = rospy.ServiceProxy("get_graph", GetGraph)().graph
        latched = rospy.wait_for_message("warehouse_graph", WarehouseGraph, timeout=60.0)
        self.assertEqual(len(served.nodes), len(latched.nodes))
        self.assertEqual(len(served.arcs), len(latched.arcs))

    def test_broken_map_is_a_named_fatal_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            mif = os.path.join(tmp, "broken.mif")
            with open(mif, "w") as f:
                f.write("Version 300\nColumns 2\n  Role Char(10)\n  Name Char(10)\nData\nPoint 1 zz\n")
            with open(os.path.join(tmp, "broken.mid"), "w") as f:
                f.write('"Dock","Dock-1"\n')
            node = subprocess.run(
                ["rosrun", "map_processing", "map_processing_node", "__name:=broken_map",
                 "_map_file:=" + mif], capture_output=True, text=True, timeout=60)
        self.assertEqual(node.returncode, 1)
        self.assertIn("broken.mif:6:", node.stdout + node.stderr)


if __name__ == "__main__":
    rospy.init_node("map_processing_node_test")
    rostest.rosrun("map_processing", "map_processing_node", MapProcessingNodeTest)
