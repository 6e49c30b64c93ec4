#!/usr/bin/env python3
"""A stand-in for a vehicle driver (docs/vehicle_topics.md) for the rostest: a kinematic
differential-drive vehicle with drifting odometry, noisy pose fixes and a lift that takes 0.5 s."""
import math
import random

import rospy
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from warehouse_msgs.msg import LiftCommand, LiftState


class Driver:
    def __init__(self):
        self.prefix = rospy.get_namespace().strip('/')
        self.truth = [rospy.get_param('~x', 0.0), rospy.get_param('~y', 0.0), rospy.get_param('~yaw', 0.0)]
        self.odom = [0.0, 0.0, 0.0]
        self.cmd = (0.0, 0.0)
        self.cmd_time = rospy.Time(0)
        self.count = 0
        self.lift_up = False
        self.lift_done = None
        self.odom_pub = rospy.Publisher('odom', Odometry, queue_size=10)
        self.fix_pub = rospy.Publisher('pose_fix', PoseWithCovarianceStamped, queue_size=10)
        self.lift_pub = rospy.Publisher('lift_state', LiftState, queue_size=10, latch=True)
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd)
        rospy.Subscriber('lift_cmd', LiftCommand, self.on_lift)
        self.publish_lift(False)
        self.ticks = 0
        rospy.Timer(rospy.Duration(0.02), self.step)

    def on_cmd(self, msg):
        self.cmd = (msg.linear.x, msg.angular.z)
        self.cmd_time = rospy.Time.now()

    def on_lift(self, msg):
        self.count += 1
        self.lift_up = msg.up
        self.lift_done = rospy.Time.now() + rospy.Duration(0.5)
        self.publish_lift(True)

    def publish_lift(self, busy):
        s = LiftState()
        s.header.stamp = rospy.Time.now()
        s.command_count = self.count
        s.up = self.lift_up
        s.busy = busy
        s.ok = True
        self.lift_pub.publish(s)

    def step(self, _):
        dt = 0.02
        v, w = self.cmd
        if (rospy.Time.now() - self.cmd_time).to_sec() > 0.5:
            v, w = 0.0, 0.0
        for pose, scale in ((self.truth, 1.0), (self.odom, 1.02)):
            pose[0] += v * scale * dt * math.cos(pose[2])
            pose[1] += v * scale * dt * math.sin(pose[2])
            pose[2] += w * dt
        now = rospy.Time.now()
        o = Odometry()
        o.header.stamp = now
        o.header.frame_id = self.prefix + '/odom'
        o.child_frame_id = self.prefix + '/base_link'
        o.pose.pose.position.x, o.pose.pose.position.y = self.odom[0], self.odom[1]
        o.pose.pose.orientation.z, o.pose.pose.orientation.w = math.sin(self.odom[2] / 2), math.cos(self.odom[2] / 2)
        o.twist.twist.linear.x, o.twist.twist.angular.z = v, w
        self.odom_pub.publish(o)
        self.ticks += 1
        if self.ticks % 10 == 0:
            f = PoseWithCovarianceStamped()
            f.header.stamp = now
            f.header.frame_id = 'map'
            f.pose.pose.position.x = self.truth[0] + random.gauss(0.0, 0.01)
            f.pose.pose.position.y = self.truth[1] + random.gauss(0.0, 0.01)
            yaw = self.truth[2] + random.gauss(0.0, 0.01)
            f.pose.pose.orientation.z, f.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            f.pose.covariance[0] = f.pose.covariance[7] = f.pose.covariance[35] = 1e-4
            self.fix_pub.publish(f)
            rospy.set_param('~truth', list(self.truth))
        if self.lift_done is not None and now >= self.lift_done:
            self.lift_done = None
            self.publish_lift(False)


if __name__ == '__main__':
    rospy.init_node('kinematic_driver')
    Driver()
    rospy.spin()
