#!/usr/bin/env python3
"""Publishes a small latched WarehouseGraph (two docks and a lane) for the roundtrip test."""
import rospy
from geometry_msgs.msg import Point
from warehouse_msgs.msg import GraphArc, GraphNode, WarehouseGraph


def make_graph():
    graph = WarehouseGraph(map_name="roundtrip", vehicle_length=0.762, vehicle_width=0.635)
    graph.header.frame_id = "map"
    graph.nodes = [
        GraphNode(id=0, x=0.0, y=0.0, kind=GraphNode.DOCK, name="Dock-1"),
        GraphNode(id=1, x=3.0, y=4.0, kind=GraphNode.LOADING, name="Loading-A", pallet_type="A"),
    ]
    # genpy names the field 'from' from_: 'from' is a Python keyword.
    graph.arcs = [GraphArc(id=0, from_=0, to=1, length=5.0, capacity=3, oneway=False,
                           points=[Point(0.0, 0.0, 0.0), Point(3.0, 4.0, 0.0)])]
    return graph


if __name__ == "__main__":
    rospy.init_node("graph_publisher")
    pub = rospy.Publisher("warehouse_graph", WarehouseGraph, queue_size=1, latch=True)
    pub.publish(make_graph())
    rospy.spin()
