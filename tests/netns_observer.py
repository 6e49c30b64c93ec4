#!/usr/bin/env python3
"""The operator's host of tests/netns_s1.py: a ROS node on a host of its own that watches a run
over the network and tells the test what it sees, one JSON object a line on stdout:

  {"event": "master_ready"}                      the master answers (then the test starts control)
  {"event": "control_ready", "port": P}          the scheduler listens on GoTo port P (its ~bound_port)
  {"event": "ready"}                             connected to control's topics: the fleet may start
  {"event": "delivered", "count": N, "mission_id": M, "vehicle": V}   a pallet_events DELIVERED
  {"event": "missed", "after": S, "seq": T}      pallet_events numbered S+1..T-1 never came
  {"event": "offline" | "online", "vehicle": V}  a vehicle_states change of a vehicle seen online before
  {"event": "metrics", ...}                      warehousim's final Metrics (its independent monitor)
  {"event": "status_metrics", ...}               warehouse_status's first complete Metrics (control's view)
  {"event": "status_all_delivered", ...}         its first Metrics with every pallet delivered
  {"event": "truck_counted", "truck": T, "pallet_type": P}   ODE: a truck's own count (sim_pallet_events)
  {"event": "collision", "detail": D}            ODE: a contact the physics world reports

The test runs in the machine's own namespace, which cannot reach the hosts' addresses: this node is
its eyes, and the proof that topics cross hosts both ways (from control and from the simulator).
"""
import json
import threading
import time

import rosgraph
import rospy
from warehouse_msgs.msg import CollisionEvent, Metrics, PalletEvent, VehicleState, VehicleStateArray

_lock = threading.Lock()


def say(event, **fields):
    with _lock:
        print(json.dumps(dict(event=event, **fields)), flush=True)


def metrics_fields(m):
    return dict(pallets=m.pallets, pallets_ordered=m.pallets_ordered, complete=m.complete, deadlocks=m.deadlocks,
                collisions=m.collisions, order_violations=m.order_violations, time_s=m.time_s,
                distance_m=m.distance_m, idle_pct=m.idle_pct, waiting_pct=m.waiting_pct, lb_s=m.lb_s,
                lb_tight_s=m.lb_tight_s, loading=list(m.loading))


class Observer:
    def __init__(self):
        self.delivered = 0
        self.last_seq = 0
        self.online = {}  # vehicle -> online in its last state; only vehicles seen online once
        self.status_done = False
        self.status_all_delivered = False
        self.subscribers = [
            rospy.Subscriber("pallet_events", PalletEvent, self.on_pallet, queue_size=256),
            rospy.Subscriber("vehicle_states", VehicleStateArray, self.on_states, queue_size=64),
            rospy.Subscriber("status_metrics", Metrics, self.on_status_metrics, queue_size=16),
        ]
        # Latched, from the simulator's host, which starts after "ready".
        rospy.Subscriber("metrics", Metrics, lambda m: say("metrics", **metrics_fields(m)), queue_size=4)
        # The ODE world's own witnesses (none with des). Subscribed before the world starts.
        rospy.Subscriber("sim_pallet_events", PalletEvent, self.on_sim_pallet, queue_size=256)
        rospy.Subscriber("collisions", CollisionEvent, lambda c: say("collision", detail=str(c)), queue_size=256)

    def connected(self):
        return all(s.get_num_connections() > 0 for s in self.subscribers)

    def on_pallet(self, event):
        # The scheduler numbers its events 1, 2, ...: a gap is an event this host never got.
        if event.seq != self.last_seq + 1:
            say("missed", after=self.last_seq, seq=event.seq)
        self.last_seq = event.seq
        if event.kind == PalletEvent.DELIVERED:
            self.delivered += 1
            say("delivered", count=self.delivered, mission_id=event.mission_id, vehicle=event.vehicle)

    def on_sim_pallet(self, event):
        if event.kind == PalletEvent.DELIVERED:
            say("truck_counted", truck=event.truck or event.station, pallet_type=event.pallet_type)

    def on_states(self, message):
        for state in message.vehicles:
            online = state.state != VehicleState.OFFLINE
            # Every vehicle is OFFLINE until its first HELLO: only changes after that are news.
            if state.vehicle not in self.online:
                if online:
                    self.online[state.vehicle] = True
                continue
            if online != self.online[state.vehicle]:
                self.online[state.vehicle] = online
                say("online" if online else "offline", vehicle=state.vehicle)

    def on_status_metrics(self, m):
        if m.complete and not self.status_done:
            self.status_done = True
            say("status_metrics", **metrics_fields(m))
        # Complete comes a little later (the planner's last mission status), or never (a collision,
        # say): these figures tell the test why.
        if 0 < m.pallets_ordered <= m.pallets and not self.status_all_delivered:
            self.status_all_delivered = True
            say("status_all_delivered", **metrics_fields(m))


def main():
    master = rosgraph.Master("/netns_observer")
    while not master.is_online():
        time.sleep(0.1)
    say("master_ready")
    rospy.init_node("netns_observer")
    while not rospy.is_shutdown() and not rospy.has_param("/task_scheduler/bound_port"):
        time.sleep(0.1)
    say("control_ready", port=rospy.get_param("/task_scheduler/bound_port"))
    observer = Observer()
    while not rospy.is_shutdown() and not observer.connected():
        time.sleep(0.05)
    say("ready")
    rospy.spin()


if __name__ == "__main__":
    main()
