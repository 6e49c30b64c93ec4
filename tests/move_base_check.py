#!/usr/bin/env python3
"""move_base in the ODE hall: one vehicle that no scheduler drives (a manual move), a goal across the hall
(the station farthest from where the vehicle stands), reached without an ODE contact; a goal in a rack and one
outside the map are aborted with the reason.

Parameters (private): vehicle (agv_1), timeout_s (wall, for the long move)."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid
from warehouse_msgs.msg import CollisionEvent, WarehouseGraph


def latest(topic, kind, timeout=60.0):
    return rospy.wait_for_message(topic, kind, timeout=timeout)


class MoveBaseCheck(unittest.TestCase):
    def send(self, client, x, y, timeout):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
        goal.target_pose.pose.orientation.w = 1.0
        for _ in range(40):  # the map is latched, but may not be in yet
            client.send_goal(goal)
            self.assertTrue(client.wait_for_result(rospy.Duration(timeout)), "no result in time")
            if "no map" not in client.get_goal_status_text():
                break
            time.sleep(0.5)
        return client.get_state(), client.get_goal_status_text()

    def test_a_goal_across_the_hall_is_reached_without_touching_a_wall(self):
        vehicle = rospy.get_param("~vehicle", "agv_1")
        collisions = []
        rospy.Subscriber("collisions", CollisionEvent, collisions.append)
        graph = latest("warehouse_graph", WarehouseGraph)
        grid = latest("map", OccupancyGrid)
        here = latest("/%s/pose" % vehicle, PoseWithCovarianceStamped, timeout=120.0).pose.pose.position
        stations = [n for n in graph.nodes if n.name]
        far = max(stations, key=lambda n: math.hypot(n.x - here.x, n.y - here.y))
        distance = math.hypot(far.x - here.x, far.y - here.y)
        rospy.loginfo("move_base_check: from (%.2f, %.2f) to %s at (%.2f, %.2f), %.1f m away", here.x, here.y,
                      far.name, far.x, far.y, distance)
        client = actionlib.SimpleActionClient("/%s/move_base" % vehicle, MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60.0)))
        state, text = self.send(client, far.x, far.y, rospy.get_param("~timeout_s", 600.0))
        self.assertEqual(state, actionlib.GoalStatus.SUCCEEDED, text)
        there = latest("/%s/pose" % vehicle, PoseWithCovarianceStamped).pose.pose.position
        self.assertLess(math.hypot(there.x - far.x, there.y - far.y), 0.1)
        time.sleep(1.0)
        self.assertEqual(collisions, [], "ODE contacts: %s" % collisions[:3])

        # Into a rack (a cell the map marks as an obstacle) and outside the map: aborted with the reason.
        res, ox, oy, w = grid.info.resolution, grid.info.origin.position.x, grid.info.origin.position.y, grid.info.width
        blocked = next(k for k, v in enumerate(grid.data) if v == 100)
        state, text = self.send(client, ox + (blocked % w + 0.5) * res, oy + (blocked // w + 0.5) * res, 10.0)
        self.assertEqual(state, actionlib.GoalStatus.ABORTED)
        self.assertIn("is in an obstacle", text)
        state, text = self.send(client, ox - 50.0, oy, 10.0)
        self.assertEqual(state, actionlib.GoalStatus.ABORTED)
        self.assertIn("outside the map", text)


if __name__ == "__main__":
    rospy.init_node("move_base_check")
    rostest.rosrun("warehouse_bringup", "move_base_check", MoveBaseCheck)
