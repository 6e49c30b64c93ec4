#!/usr/bin/env python3
"""Node wiring: vehicle states in, assignments out; pallet events update the mission status."""
import unittest

import rospy
import rostest
from warehouse_msgs.msg import (AssignmentArray, GraphNode, MissionStatus, PalletEvent,
                                VehicleState, VehicleStateArray, WarehouseGraph)


class MissionPlannerNodeTest(unittest.TestCase):
    def setUp(self):
        self.assignments = []
        self.status = None
        rospy.Subscriber("assignments", AssignmentArray, self.assignments.append)
        rospy.Subscriber("mission_status", MissionStatus, self.on_status)
        self.states = rospy.Publisher("vehicle_states", VehicleStateArray, queue_size=1, latch=True)
        self.events = rospy.Publisher("pallet_events", PalletEvent, queue_size=16)
        graph = rospy.wait_for_message("warehouse_graph", WarehouseGraph, timeout=60.0)
        self.docks = [n for n in graph.nodes if n.kind == GraphNode.DOCK]

    def on_status(self, status):
        self.status = status

    def wait_for(self, condition, timeout=30.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            if condition():
                return True
            rospy.sleep(0.05)
        return False

    def test_idle_vehicles_get_released_missions(self):
        self.assertTrue(self.wait_for(lambda: self.status is not None and self.status.pending == 12))
        states = VehicleStateArray()
        for k, dock in enumerate(self.docks):
            states.vehicles.append(VehicleState(vehicle="agv_%d" % (k + 1), state=VehicleState.IDLE,
                                                last_node=dock.id, mission_id=-1))
        self.states.publish(states)
        self.assertTrue(self.wait_for(lambda: sum(len(a.assignments) for a in self.assignments) >= 4))
        assigned = [a for batch in self.assignments for a in batch.assignments]
        self.assertEqual(sorted(a.vehicle for a in assigned), ["agv_1", "agv_2", "agv_3", "agv_4"])
        self.assertEqual(len({a.mission.id for a in assigned}), 4)
        # S2: Truck-2 releases only its last stop's group (one A) first.
        self.assertLessEqual(sum(1 for a in assigned if a.mission.output_station == "Truck-2"), 1)
        self.assertTrue(all(a.cost > 0 for a in assigned))
        self.assertTrue(self.wait_for(lambda: self.status.active == 4 and self.status.pending == 8))

        first = assigned[0]
        # Events are not latched: send them only once the planner listens.
        self.assertTrue(self.wait_for(lambda: self.events.get_num_connections() > 0))
        for kind in (PalletEvent.PICKED, PalletEvent.DELIVERED):
            self.events.publish(PalletEvent(kind=kind, mission_id=first.mission.id, vehicle=first.vehicle,
                                            pallet_type=first.mission.pallet_type))
            rospy.sleep(0.2)
        self.assertTrue(self.wait_for(lambda: self.status.done == 1 and self.status.active == 3))


if __name__ == "__main__":
    rospy.init_node("mission_planner_node_test")
    rostest.rosrun("mission_planner", "mission_planner_node", MissionPlannerNodeTest)
