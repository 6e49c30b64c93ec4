#!/usr/bin/env python3
"""task_scheduler with one vehicle on vmac2011's lane graph, driven line by line over its GoTo port by
this test acting as vehicle agv_1 (which drives instantly) and on ROS as the mission planner (issue
13):
- reports the scheduler must not take in are answered with ERROR and do not count in the
  lock-step's `reports`: an ARRIVED for a GOTO never sent, a LIFTED for a LIFT never sent, a time
  of 1e10 s (which used to kill the node in ros::Time), a time going back;
- the two halves of the planner's answer (mission_status, assignments) may arrive in either order:
  with the status first, the vehicle freed by a delivery is still sent home (it used to wait for a
  poke that never came).
"""
import threading
import time
import unittest

import rospy
import rostest
from warehouse_msgs.msg import (Assignment, AssignmentArray, Mission, MissionStatus, PalletEvent, VehicleState,
                                VehicleStateArray)

from goto_line_client import GotoLineClient, fields, fleet_key, scheduler_port, vehicle_key


def is_error_for(seq):
    return lambda line: line.startswith("0 ERROR ref=%d " % seq)


class SchedulerReportsCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.states = None
        cls.events = []
        cls.status_pub = rospy.Publisher("mission_status", MissionStatus, queue_size=16, latch=True)
        cls.assignments_pub = rospy.Publisher("assignments", AssignmentArray, queue_size=16)
        rospy.Subscriber("vehicle_states", VehicleStateArray, cls.on_states)
        rospy.Subscriber("pallet_events", PalletEvent, cls.on_event)
        cls.vehicle = GotoLineClient(scheduler_port())
        welcome = cls.vehicle.hello("agv_1", key=vehicle_key(fleet_key(), "agv_1"))
        assert welcome and welcome.startswith("0 WELCOME"), welcome
        cls.answered = 0
        # The first answer: mission 0 for agv_1, deliverable at once.
        revision = cls.wait_states(lambda s: s.vehicles and s.vehicles[0].state != VehicleState.OFFLINE).revision
        mission = Mission(id=0, pallet_type="A", input_station="Loading-A", output_station="Truck-1", stop=1, group=0)
        cls.answer(revision, [Assignment(vehicle="agv_1", mission=mission, cost=0.0)])

    @classmethod
    def on_states(cls, message):
        with cls.lock:
            cls.states = message

    @classmethod
    def on_event(cls, message):
        with cls.lock:
            cls.events.append(message)

    @classmethod
    def wait_states(cls, match, timeout_s=10.0):
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            with cls.lock:
                states = cls.states
            if states is not None and match(states):
                return states
            time.sleep(0.01)  # wall time: ROS delivers the states on its own thread
        raise AssertionError("no vehicle_states as expected within %.0f s; last: %s" % (timeout_s, cls.states))

    @classmethod
    def answer(cls, revision, assignments, status_first=True):
        """The planner's answer to revision: the status first, unless told otherwise, then the
        assignments, far enough apart that the scheduler gets them in that order."""
        status = MissionStatus(answers=revision, deliverable=[0])
        batch = AssignmentArray(answers=revision, assignments=assignments, method="test")
        first, second = ((cls.status_pub, status), (cls.assignments_pub, batch))[::1 if status_first else -1]
        first[0].publish(first[1])
        time.sleep(0.3)
        second[0].publish(second[1])
        cls.answered = revision

    def reports_counted(self):
        """agv_1's reports in the next vehicle_states published from now on."""
        with self.lock:
            before = self.states
        states = self.wait_states(lambda s: s is not before)
        return states.vehicles[0].reports

    def next_goto(self):
        """The next command, which must be a GOTO: its seq and node."""
        line = self.vehicle.next_command()
        self.assertIsNotNone(line, "no GOTO from the scheduler")
        self.assertIn(" GOTO ", line)
        return int(line.split()[0]), fields(line)["node"]

    def expect_refused(self, text, reason):
        seq = self.vehicle.send_data(text)
        line = self.vehicle.wait_for(is_error_for(seq))
        self.assertIsNotNone(line, "'%s' was not answered with ERROR" % text)
        self.assertIn(reason, line.replace("%20", " "))

    def test_1_reports_the_scheduler_cannot_take_are_refused_and_not_counted(self):
        goto, node = self.next_goto()
        self.expect_refused("ARRIVED goto=999 node=0", "GOTO 999 is not under way for agv_1")
        self.expect_refused("LIFTED lift=998 ok=1", "LIFT 998 is not under way for agv_1")
        self.expect_refused("ARRIVED goto=%d node=%s time=1e10" % (goto, node), "report_time_tolerance_s")
        self.assertEqual(self.reports_counted(), 0, "refused reports must not count in the lock-step")
        # The node is alive and takes a good report; then one whose time goes back is refused.
        now = rospy.get_time()
        seq = self.vehicle.send_data("ARRIVED goto=%d node=%s time=%.6f" % (goto, node, now))
        seen = []
        self.assertIsNotNone(self.vehicle.wait_for(lambda l: l == "0 ACK ack=%d" % seq, seen=seen))
        self.assertFalse([l for l in seen if l.startswith("0 ERROR")], seen)
        self.assertEqual(self.reports_counted(), 1)
        goto, node = self.next_goto()
        self.expect_refused("ARRIVED goto=%d node=%s time=%.6f" % (goto, node, now - 5.0), "must not go back")
        self.assertEqual(self.reports_counted(), 1)
        self.vehicle.send_data("ARRIVED goto=%d node=%s time=%.6f" % (goto, node, now + 0.1))

    def test_2_a_delivery_sends_the_vehicle_home_whichever_half_of_the_answer_comes_first(self):
        # Teleport through the mission: every GOTO arrived, every LIFT done, every revision answered
        # with the status first.
        delivered_at = None
        deadline = time.time() + 60.0
        while time.time() < deadline:
            line = self.vehicle.next_command(timeout_s=0.2)
            if line is not None and " GOTO " in line:
                if delivered_at is not None:
                    return  # sent home after the delivery: the planner's answer poked the scheduler
                self.vehicle.send_data("ARRIVED goto=%s node=%s" % (line.split()[0], fields(line)["node"]))
            elif line is not None:
                self.vehicle.send_data("LIFTED lift=%s ok=1" % line.split()[0])
            with self.lock:
                states = self.states
                if delivered_at is None and any(e.kind == PalletEvent.DELIVERED for e in self.events):
                    delivered_at = time.time()
            if states is not None and states.revision > self.answered:
                self.answer(states.revision, [])
            if delivered_at is not None and time.time() - delivered_at > 10.0:
                break
        self.assertIsNotNone(delivered_at, "the mission was not delivered")
        self.fail("after the delivery and the planner's answer (status first) agv_1 was not sent home")


if __name__ == "__main__":
    rospy.init_node("scheduler_reports_check")
    rostest.rosrun("warehouse_bringup", "scheduler_reports_check", SchedulerReportsCheck)
