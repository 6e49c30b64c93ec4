#!/usr/bin/env python3
"""Plays a hostile client on the GoTo port, which claims to be agv_1 without agv_1's key (issue 13,
findings 1 and 2, and item 2, vehicle authentication).

Before the fleet connects it tries to take agv_1's session twice, with a HELLO without a proof and
with a made-up one, and would then send reports for commands never sent (one with a time of 1e10 s)
if it ever got a session. Only then does it let the simulated fleet connect, by publishing the
scheduler's port in ~port (the fleet's port_param). Once the real agv_1 is online it tries once
more, asking to resume agv_1's session, which must neither take nor disturb it: the run that follows
must be exactly the batch run.

Each attempt's answer (the REFUSED or WELCOME line, or "no answer") is appended to ~outcomes, which
the scenario check asserts on; whatever the answers, the fleet is let in."""
import secrets
import time

import rospy
from warehouse_msgs.msg import VehicleState, VehicleStateArray

from goto_line_client import GotoLineClient, scheduler_port

BOGUS = ["ARRIVED goto=999 node=0", "ARRIVED goto=998 node=0 time=1e10", "LIFTED lift=997 ok=1 time=0"]
outcomes = []


def attempt(port, what, proof=None, resume=""):
    """One HELLO as agv_1 on a connection of its own; its answer, recorded in ~outcomes."""
    vehicle = GotoLineClient(port)
    nonce = vehicle.challenge()
    line = "0 HELLO version=2 vehicle=agv_1" + resume
    if proof is not None:
        line += " proof=" + proof
    vehicle.send(line)
    answer = vehicle.wait_for(lambda l: l.startswith("0 WELCOME") or l.startswith("0 REFUSED"))
    rospy.loginfo("hostile_vehicle: %s (nonce %s): %s", what, nonce, answer)
    if answer is not None and answer.startswith("0 WELCOME"):
        # Taken over: do the damage the scheduler must survive (and the check reports).
        for text in BOGUS:
            seq = vehicle.send_data(text)
            reply = vehicle.wait_for(lambda l, seq=seq: l.startswith("0 ERROR ref=%d " % seq), timeout_s=2.0)
            rospy.logerr("hostile_vehicle: took agv_1's session; '%d %s': %s", seq, text, reply)
    vehicle.close()
    outcomes.append(answer or "no answer")
    rospy.set_param("~outcomes", outcomes)
    return answer


def wait_agv_1_online(timeout_s=120.0):
    """Whether the scheduler's vehicle states show agv_1 online (the real one has its session)."""
    end = time.time() + timeout_s  # wall time: the ROS clock is the simulation's
    while time.time() < end and not rospy.is_shutdown():
        try:
            states = rospy.wait_for_message("vehicle_states", VehicleStateArray, timeout=1.0)
        except rospy.ROSException:
            continue
        if any(v.vehicle == "agv_1" and v.state != VehicleState.OFFLINE for v in states.vehicles):
            return True
    return False


def main():
    rospy.init_node("hostile_vehicle")
    port = scheduler_port()
    attempt(port, "HELLO as agv_1 without a proof")
    attempt(port, "HELLO as agv_1 with a made-up proof", proof=secrets.token_hex(32))
    rospy.set_param("~port", port)
    rospy.loginfo("hostile_vehicle: the fleet may connect to port %d", port)
    if wait_agv_1_online():
        attempt(port, "HELLO as agv_1 asking to resume its session, with a made-up proof",
                proof=secrets.token_hex(32), resume=" session=s-1 last_seq=0")
    else:
        outcomes.append("agv_1 never came online")
        rospy.set_param("~outcomes", outcomes)
    rospy.spin()


if __name__ == "__main__":
    main()
