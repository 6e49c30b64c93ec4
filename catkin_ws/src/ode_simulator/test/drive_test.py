#!/usr/bin/env python3
"""The node as a robot driver: cmd_vel drives agv_1 to a point, odometry follows the ground truth."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import MarkerArray
from warehouse_msgs.msg import LiftCommand, LiftState


def yaw(pose):
    q = pose.orientation
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


class DriveTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("ode_simulator_drive_test")
        cls.odom = None
        cls.truth = None
        cls.lift = []
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        rospy.Subscriber("/agv_1/odom", Odometry, lambda m: setattr(cls, "odom", m))
        rospy.Subscriber("/agv_1/ground_truth", Odometry, lambda m: setattr(cls, "truth", m))
        rospy.Subscriber("/agv_1/lift_state", LiftState, cls.lift.append)
        cls.cmd = rospy.Publisher("/agv_1/cmd_vel", Twist, queue_size=10)
        cls.lift_cmd = rospy.Publisher("/agv_1/lift_cmd", LiftCommand, queue_size=10, latch=True)
        rospy.wait_for_message("/clock", Clock, timeout=60.0)
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while (cls.odom is None or cls.truth is None or cls.cmd.get_num_connections() == 0) and \
                rospy.Time.now() < deadline:
            rospy.sleep(0.1)

    def drive(self, goal_x, seconds):
        """P-control on odometry towards (goal_x, 0) in the odometry frame, at 20 Hz simulated."""
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            p = self.odom.pose.pose
            dx, dy = goal_x - p.position.x, -p.position.y
            dist = math.hypot(dx, dy)
            t = Twist()
            if dist > 0.01:
                heading = wrap(math.atan2(dy, dx) - yaw(p)) if dist > 0.1 else 0.0
                t.linear.x = max(-0.5, min(0.8, 1.5 * dist * math.cos(heading) * (1 if dx >= 0 else -1)))
                t.angular.z = 2.0 * heading
            self.cmd.publish(t)
            rospy.sleep(0.05)

    def test_1_drive_to_a_point(self):
        self.assertIsNotNone(self.odom, "no /agv_1/odom")
        self.assertIsNotNone(self.truth, "no /agv_1/ground_truth")
        self.assertEqual(self.odom.header.frame_id, "agv_1/odom")
        self.assertEqual(self.odom.child_frame_id, "agv_1/base_link")
        self.assertEqual(self.truth.header.frame_id, "map")
        start = self.truth.pose.pose
        start_odom = self.odom.pose.pose
        self.drive(1.0, 8.0)
        end = self.truth.pose.pose
        h = yaw(start)
        goal = (start.position.x + math.cos(h), start.position.y + math.sin(h))
        reached = math.hypot(end.position.x - goal[0], end.position.y - goal[1])
        self.assertLess(reached, 0.1, "ground truth %.3f m from the goal" % reached)
        # Odometry against ground truth: the displacement seen from the start pose.
        dx, dy = end.position.x - start.position.x, end.position.y - start.position.y
        true_local = (math.cos(h) * dx + math.sin(h) * dy, -math.sin(h) * dx + math.cos(h) * dy)
        o = self.odom.pose.pose
        odom_local = (o.position.x - start_odom.position.x, o.position.y - start_odom.position.y)
        err = math.hypot(true_local[0] - odom_local[0], true_local[1] - odom_local[1])
        # Wheel odometry drifts with slip, more when on a loaded machine the commands above reach the simulator
        # unevenly (it runs at twice real time; CI once saw 6.5 cm): 8 % of the metre driven, as a real
        # differential drive allows; a broken odometry is off by far more.
        self.assertLess(err, 0.08, "odometry %s vs truth %s" % (odom_local, true_local))
        self.assertLess(abs(wrap((yaw(end) - h) - (yaw(o) - yaw(start_odom)))), 0.05)

    def test_2_stops_without_cmd_vel(self):
        t = Twist()
        t.linear.x = 0.3
        for _ in range(10):
            self.cmd.publish(t)
            rospy.sleep(0.05)
        self.assertGreater(abs(self.truth.twist.twist.linear.x), 0.1)
        rospy.sleep(1.5)  # timeout 0.5 s, then the motors brake
        self.assertLess(abs(self.truth.twist.twist.linear.x), 0.02)

    def test_3_lift_where_no_pallet_is_refused(self):
        self.lift_cmd.publish(LiftCommand(up=True))
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while not any(s.command_count >= 1 for s in self.lift) and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        answers = [s for s in self.lift if s.command_count >= 1]
        self.assertTrue(answers, "no LiftState answering the command")
        self.assertFalse(answers[0].ok)
        self.assertEqual(answers[0].reason, "no pallet here")
        self.assertFalse(answers[0].loaded)
        self.assertTrue(any(s.busy and s.command_count == 0 for s in self.lift), "the lift was never busy")

    def test_4_sensors(self):
        fix = rospy.wait_for_message("/agv_1/pose_fix", PoseWithCovarianceStamped, timeout=10.0)
        self.assertEqual(fix.header.frame_id, "map")
        truth = self.truth.pose.pose.position
        self.assertLess(math.hypot(fix.pose.pose.position.x - truth.x, fix.pose.pose.position.y - truth.y), 0.2)
        scan = rospy.wait_for_message("/agv_1/scan", LaserScan, timeout=10.0)
        self.assertEqual(scan.header.frame_id, "agv_1/base_link")
        self.assertTrue(any(r < scan.range_max for r in scan.ranges), "the laser sees no wall")
        tf = self.tf_buffer.lookup_transform("agv_1/odom", "agv_1/base_link", rospy.Time(0), rospy.Duration(10.0))
        odom = self.odom.pose.pose.position
        self.assertLess(math.hypot(tf.transform.translation.x - odom.x, tf.transform.translation.y - odom.y), 0.05)
        markers = rospy.wait_for_message("/ode_simulator/markers", MarkerArray, timeout=10.0)
        self.assertEqual(sum(1 for m in markers.markers if m.ns == "vehicles"), 4)
        self.assertTrue(any(m.ns == "walls" and m.points for m in markers.markers))
        self.assertTrue(any(m.ns == "pallets" for m in markers.markers))


if __name__ == "__main__":
    rostest.rosrun("ode_simulator", "ode_simulator_drive", DriveTest)
