#!/usr/bin/env python3
"""Kills a node of a running system with SIGKILL at given instants of simulated time, as a crash would.

Parameters (private): node (e.g. /mission_planner), at_s (a list of /clock times), and optionally
while_lifting (a warehouse_msgs/LiftState topic, e.g. /agv_3/lift_state): each kill then waits, from its
instant on, until that lift is travelling, the moment a restarted goto_bridge must not turn into a failed
lift. Each kill waits for the node to be back (respawned: another pid) after the previous one. What it did
goes to ~killed: one "pid@t" per kill, so a test can assert the kills happened rather than pass without them.
"""
import os
import signal
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from warehouse_msgs.msg import LiftState


def node_pid(node):
    """The node's pid, or None while it is not registered or does not answer."""
    try:
        uri = rosnode.get_api_uri(rosgraph.Master(rospy.get_name()), node, skip_cache=True)
        if not uri:
            return None
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
        return pid if code == 1 else None
    except (OSError, rosnode.ROSNodeIOException, xmlrpc.client.Error):
        return None


def assert_kills(testcase):
    """For a scenario check: ~kills_param names kill_node lists ("" or a comma-separated list of them), which
    must hold ~kills kills in all: a crash test that crashed nothing proves nothing."""
    params = [p for p in rospy.get_param("~kills_param", "").split(",") if p]
    if not params:
        return
    killed = [k for p in params for k in rospy.get_param(p, [])]
    rospy.loginfo("kills: %s", killed)
    testcase.assertEqual(len(killed), rospy.get_param("~kills"), killed)


def main():
    rospy.init_node("kill_node")
    node = rospy.get_param("~node")
    instants = sorted(float(t) for t in rospy.get_param("~at_s"))
    lifting = [False]
    lift_topic = rospy.get_param("~while_lifting", "")
    if lift_topic:
        rospy.Subscriber(lift_topic, LiftState, lambda msg: lifting.__setitem__(0, msg.busy))
    killed = []
    rospy.set_param("~killed", killed)
    last_pid = None
    for at in instants:
        while not rospy.is_shutdown() and (rospy.get_time() < at or (lift_topic and not lifting[0])):
            time.sleep(0.01)  # wall time: the simulated clock may run much faster
        pid = None
        while not rospy.is_shutdown() and (pid is None or pid == last_pid):
            pid = node_pid(node)
            time.sleep(0.05)
        if rospy.is_shutdown():
            return
        os.kill(pid, signal.SIGKILL)
        last_pid = pid
        killed.append("%d@%.1f" % (pid, rospy.get_time()))
        rospy.set_param("~killed", killed)
        rospy.logwarn("kill_node: killed %s (pid %d) at t=%.1f s", node, pid, rospy.get_time())
    rospy.spin()


if __name__ == "__main__":
    main()
