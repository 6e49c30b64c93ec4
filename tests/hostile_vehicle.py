#!/usr/bin/env python3
"""Plays a hostile vehicle before the fleet connects (issue 13, findings 1 and 2): takes agv_1's
GoTo session first and sends it reports for commands never sent, one with a time of 1e10 s, then
leaves. Only then does it let the simulated fleet connect, by publishing the scheduler's port in
~port (the fleet's port_param), so that the run that follows must be exactly the batch run: bogus
reports must neither kill the scheduler nor count in the lock-step.

Whatever the replies, the fleet is let in: the scenario check judges the run. The replies are
logged (tests/scheduler_reports_check.py checks them one by one)."""
import rospy

from goto_line_client import GotoLineClient, scheduler_port

BOGUS = ["ARRIVED goto=999 node=0", "ARRIVED goto=998 node=0 time=1e10", "LIFTED lift=997 ok=1 time=0"]


def main():
    rospy.init_node("hostile_vehicle")
    port = scheduler_port()
    vehicle = GotoLineClient(port)
    welcome = vehicle.hello("agv_1")
    rospy.loginfo("hostile_vehicle: HELLO as agv_1: %s", welcome)
    for text in BOGUS:
        seq = vehicle.send_data(text)
        reply = vehicle.wait_for(lambda line, seq=seq: line.startswith("0 ERROR ref=%d " % seq), timeout_s=2.0)
        if reply is None:
            rospy.logerr("hostile_vehicle: '%d %s' was not answered with ERROR", seq, text)
        else:
            rospy.loginfo("hostile_vehicle: '%d %s': %s", seq, text, reply)
    vehicle.close()
    rospy.set_param("~port", port)
    rospy.loginfo("hostile_vehicle: gone; the fleet may connect to port %d", port)
    rospy.spin()


if __name__ == "__main__":
    main()
