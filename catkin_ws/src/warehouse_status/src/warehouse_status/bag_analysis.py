"""Table III and the trucks' loading sequences recomputed from a recorded run, with the definitions of
warehouse_status's core (warehouse_state.cpp), which are warehouse_model's (run_metrics.cpp).

Only the events are read (warehouse_graph, assignments, mission_status, vehicle_states, pallet_events,
collisions, and the truck orders' missions warehouse_status publishes latched), never
warehouse_status's figures, so the analysis checks the live report instead of copying it.
"""
import heapq
import math
import os

PRODUCED, PICKED, DELIVERED, UNDELIVERABLE, RETURNED, STRANDED = range(6)
STATE_NAMES = ["idle", "moving", "waiting", "lifting", "fault", "offline"]
STATE_COLOURS = ["#999999", "#1acc33", "#ff9900", "#3366ff", "#e61a1a", "#1a1a1a"]
LOADING, UNLOADING, DOCK = 1, 2, 3
INPUT_TOPICS = ["warehouse_status/missions", "warehouse_graph", "assignments", "mission_status", "vehicle_states", "pallet_events",
                "collisions"]


class LaneGraph:
    """The lane graph of a WarehouseGraph message, with map_processing's shortest paths."""

    def __init__(self, message):
        self.name = os.path.splitext(os.path.basename(message.map_name))[0]
        self.nodes = list(message.nodes)
        self.arcs = list(message.arcs)
        self.out = [[] for _ in self.nodes]
        for arc in self.arcs:
            self.out[arc.from_].append(arc.id)
            if not arc.oneway:
                self.out[arc.to].append(arc.id)

    def other_end(self, arc_id, node):
        arc = self.arcs[arc_id]
        return arc.to if arc.from_ == node else arc.from_

    def find_station(self, name):
        for node in self.nodes:
            if node.name == name:
                return node.id
        return None

    def stations(self, kind):
        return [node.id for node in self.nodes if node.kind == kind]

    def shortest_path(self, source, target):
        """(length, arcs) by Dijkstra on arc length; (inf, []) if unreachable."""
        dist = {source: 0.0}
        via = {}
        queue = [(0.0, source)]
        while queue:
            d, node = heapq.heappop(queue)
            if node == target:
                break
            if d > dist.get(node, math.inf):
                continue
            for arc_id in self.out[node]:
                nxt = self.other_end(arc_id, node)
                nd = d + self.arcs[arc_id].length
                if nd < dist.get(nxt, math.inf):
                    dist[nxt] = nd
                    via[nxt] = arc_id
                    heapq.heappush(queue, (nd, nxt))
        if target not in dist:
            return math.inf, []
        arcs, node = [], target
        while node != source:
            arcs.append(via[node])
            node = self.other_end(via[node], node)
        return dist[target], arcs[::-1]

    def distance(self, source, target):
        """What a vehicle drove between two reported nodes: the shortest arc joining them, else the
        shortest path, 0 if unknown (WarehouseState::graphDistance)."""
        n = len(self.nodes)
        if source >= n or target >= n or source == target:
            return 0.0
        direct = [self.arcs[a].length for a in self.out[source] if self.other_end(a, source) == target]
        best = min(direct) if direct else self.shortest_path(source, target)[0]
        return best if math.isfinite(best) else 0.0

    def path_points(self, source, target):
        """The lane geometry driven from source to target, as (xs, ys)."""
        xs, ys = [], []
        if source >= len(self.nodes) or target >= len(self.nodes):
            return xs, ys
        direct = [a for a in self.out[source] if self.other_end(a, source) == target]
        arcs = [min(direct, key=lambda a: self.arcs[a].length)] if direct else self.shortest_path(source, target)[1]
        node = source
        for arc_id in arcs:
            points = list(self.arcs[arc_id].points)
            if self.arcs[arc_id].from_ != node:
                points.reverse()
            xs += [p.x for p in points]
            ys += [p.y for p in points]
            node = self.other_end(arc_id, node)
        return xs, ys


class Mission:
    def __init__(self, message):
        self.id = message.id
        self.pallet_type = message.pallet_type
        self.truck = message.output_station
        self.stop = message.stop
        self.group = message.group


class RunAnalysis:
    """The run's events applied as WarehouseState applies them, out-of-order and duplicate ones ignored."""

    def __init__(self, production_delay_s=5.0, deadlock_timeout_s=120.0):
        self.deadlock_timeout_s = deadlock_timeout_s
        self.last_activity = 0.0
        self.in_deadlock = False
        self.deadlocks = 0
        # How the vehicles move: the graph's (WarehouseGraph's vehicle_speed, lift_up_s, lift_down_s), once it comes.
        self.speed, self.lift_up_s, self.lift_down_s = 0.5, 2.0, 2.0
        self.production_delay_s = production_delay_s
        self.graph = None
        self.missions = {}
        self.ordered = 0
        self.progress = None
        self.progress_stamp = -1.0
        self.assignment_stamps = {}
        self.vehicles = {}  # name -> dict(stamp, node, distance, samples[(t, distance, idle, waiting)], states[(t, state)], nodes[(t, node)])
        self.vehicle_order = []
        self.deliveries = []  # (truck, type, mission, vehicle, time)
        self.kinds_seen = {}
        self.pallet_stamps = {}
        self.last_returned = {}
        self.collision_stamps = {}
        self.collisions = 0
        self.rejected = 0
        self.now = 0.0

    # -- events --------------------------------------------------------------------------------
    def apply(self, topic, message):
        topic = topic.lstrip("/")
        if topic == "warehouse_graph":
            if self.graph is None:
                if not message.vehicle_speed > 0 or not message.lift_up_s >= 0 or not message.lift_down_s >= 0:
                    raise ValueError("warehouse_graph: vehicle_speed %s, lift_up_s %s, lift_down_s %s: not how vehicles "
                                     "move (a bag older than these fields wants warehouse_msgs' migration rules)" %
                                     (message.vehicle_speed, message.lift_up_s, message.lift_down_s))
                self.graph = LaneGraph(message)
                self.speed, self.lift_up_s, self.lift_down_s = message.vehicle_speed, message.lift_up_s, message.lift_down_s
            else:
                self.rejected += 1
        elif topic == "warehouse_status/missions":
            if message.missions:
                for mission in message.missions:
                    self._learn(mission)
                self.ordered = max(self.ordered, len(message.missions))
            else:
                self.rejected += 1
        elif topic == "mission_status":
            self._mission_status(message)
        elif topic == "assignments":
            for assignment in message.assignments:
                self._assignment(assignment, message.header.stamp.to_sec())
        elif topic == "vehicle_states":
            for state in message.vehicles:
                stamp = state.header.stamp if not state.header.stamp.is_zero() else message.header.stamp
                self._vehicle_state(state, stamp.to_sec())
        elif topic == "pallet_events":
            self._pallet_event(message, message.header.stamp.to_sec())
        elif topic == "collisions":
            self._collision(message, message.header.stamp.to_sec())

    def _learn(self, mission_message):
        self.missions[mission_message.id] = Mission(mission_message)

    def _mission_status(self, message):
        time = message.header.stamp.to_sec()
        if time < self.progress_stamp:
            self.rejected += 1
            return
        self.progress_stamp = time
        self.now = max(self.now, time)
        self.progress = message
        for mission in message.missions_pending:
            self._learn(mission)
        self.ordered = max(self.ordered, message.pending + message.active + message.done + message.undeliverable)

    def _assignment(self, assignment, time):
        # Only the missions matter for the figures (a settled mission's assignment changes none).
        if not assignment.vehicle or time < self.assignment_stamps.get(assignment.vehicle, -math.inf):
            self.rejected += 1
            return
        self.assignment_stamps[assignment.vehicle] = time
        self.now = max(self.now, time)
        self._learn(assignment.mission)

    def _vehicle_state(self, state, time):
        if not state.vehicle:
            self.rejected += 1
            return
        if state.vehicle not in self.vehicles:
            self.vehicles[state.vehicle] = dict(stamp=-1.0, node=None, moving=0.0, distance=0.0, samples=[], states=[], nodes=[])
            self.vehicle_order.append(state.vehicle)
        v = self.vehicles[state.vehicle]
        if time < v["stamp"]:
            self.rejected += 1
            return
        if v["stamp"] < 0.0 or state.last_node != v["node"] or state.moving_s > v["moving"]:
            self.last_activity = max(self.last_activity, time)
        v["moving"] = state.moving_s
        if state.distance_m > 0.0:
            v["distance"] = state.distance_m
        elif v["stamp"] >= 0.0 and state.last_node != v["node"] and self.graph is not None:
            v["distance"] += self.graph.distance(v["node"], state.last_node)
        v["node"], v["stamp"] = state.last_node, time
        self.now = max(self.now, time)
        sample = (time, v["distance"], state.idle_s, state.waiting_s)
        if v["samples"] and v["samples"][-1][0] == time:
            v["samples"][-1] = sample
        else:
            v["samples"].append(sample)
        v["states"].append((time, state.state))
        if not v["nodes"] or v["nodes"][-1][1] != state.last_node:
            v["nodes"].append((time, state.last_node))
        # WarehouseState::checkDeadlock
        missions_left = max(self.ordered, len(self.missions)) > 0 and not self.all_done()
        stuck = missions_left and time - self.last_activity > self.deadlock_timeout_s
        if stuck and not self.in_deadlock:
            self.deadlocks += 1
        self.in_deadlock = stuck

    def _pallet_event(self, event, time):
        mission = self.missions.get(event.mission_id)
        if event.mission_id < 0:
            self.rejected += 1
            return
        truck = event.truck or (mission.truck if mission else "")
        pallet_type = event.pallet_type or (mission.pallet_type if mission else "")
        if event.kind == DELIVERED and not truck:
            self.rejected += 1
            return
        if time < self.pallet_stamps.get(event.mission_id, -math.inf):
            self.rejected += 1
            return
        seen = self.kinds_seen.setdefault(event.mission_id, set())
        if event.kind == STRANDED:
            # On a vehicle that broke down: the mission is picked anew, with another pallet.
            if PICKED not in seen or seen & {DELIVERED, UNDELIVERABLE}:
                self.rejected += 1
                return
            seen.discard(PICKED)
            self.pallet_stamps[event.mission_id] = time
            return
        if event.kind == RETURNED:
            if self.last_returned.get(event.mission_id) == (event.vehicle, time):
                self.rejected += 1
                return
            self.last_returned[event.mission_id] = (event.vehicle, time)
        elif event.kind in seen:
            self.rejected += 1
            return
        if event.kind in (DELIVERED, UNDELIVERABLE) and seen & {DELIVERED, UNDELIVERABLE}:
            self.rejected += 1
            return
        seen.add(event.kind)
        self.pallet_stamps[event.mission_id] = time
        self.now = max(self.now, time)
        self.last_activity = max(self.last_activity, time)
        if event.kind == DELIVERED:
            stop = mission.stop if mission else 0
            self.deliveries.append(dict(truck=truck, type=pallet_type, mission=event.mission_id,
                                        vehicle=event.vehicle, time=time, stop=stop))

    def _collision(self, event, time):
        if not event.a or not event.b:
            self.rejected += 1
            return
        key = tuple(sorted((event.a, event.b)))
        last = self.collision_stamps.get(key)
        if last is not None and time <= last:
            self.rejected += 1
            return
        self.collision_stamps[key] = time
        self.now = max(self.now, time)
        self.collisions += 1

    # -- figures -------------------------------------------------------------------------------
    def groups(self):
        """Per truck, per loading group index, the missions (WarehouseState::plan)."""
        groups = {}
        for mission_id in sorted(self.missions):
            m = self.missions[mission_id]
            truck = groups.setdefault(m.truck, [])
            while len(truck) <= m.group:
                truck.append([])
            truck[m.group].append(m)
        return groups

    def order_violations(self):
        expected = {}
        for truck, groups in self.groups().items():
            expected[truck] = []
            for group in groups:
                counts = {}
                for m in group:
                    counts[m.pallet_type] = counts.get(m.pallet_type, 0) + 1
                expected[truck].append(counts)
        violations = {}
        for d in self.deliveries:
            violations.setdefault(d["truck"], 0)
            groups = expected.get(d["truck"])
            if groups is None:
                violations[d["truck"]] += 1
                continue
            while groups and not groups[0]:
                groups.pop(0)
            if not groups or d["type"] not in groups[0]:
                violations[d["truck"]] += 1
                continue
            groups[0][d["type"]] -= 1
            if groups[0][d["type"]] == 0:
                del groups[0][d["type"]]
        return violations

    def loading_sequences(self):
        """Table II's notation (warehouse_model::loadingSequences)."""
        groups = self.groups()
        sequences, delivered = {}, {}
        for d in self.deliveries:
            sequence = sequences.get(d["truck"], "")
            boundary = 0
            for group in groups.get(d["truck"], []):
                boundary += len(group)
                if delivered.get(d["truck"], 0) == boundary and boundary > 0:
                    sequence += "-"
            sequences[d["truck"]] = sequence + d["type"]
            delivered[d["truck"]] = delivered.get(d["truck"], 0) + 1
        return {truck: sequence[::-1] for truck, sequence in sequences.items()}

    def lower_bound(self):
        """warehouse_model::timeLowerBound."""
        g = self.graph
        if g is None or not self.missions or not self.vehicles:
            return 0.0
        docks = g.stations(DOCK)
        lifts = self.lift_up_s + self.lift_down_s
        loaded_work = longest_single = production = 0.0
        pallets_at = {}
        paths = {}

        def length(a, b):
            if (a, b) not in paths:
                paths[(a, b)] = g.shortest_path(a, b)[0]
            return paths[(a, b)]

        for mission_id in sorted(self.missions):
            mission = self.missions[mission_id]
            truck = g.find_station(mission.truck)
            best_loaded = best_single = math.inf
            best_station = None
            for loading in g.stations(LOADING):
                if g.nodes[loading].pallet_type != mission.pallet_type or truck is None:
                    continue
                loaded = length(loading, truck)
                from_dock = min([length(dock, loading) for dock in docks], default=math.inf)
                if loaded < best_loaded:
                    best_loaded, best_station = loaded, loading
                best_single = min(best_single, from_dock + loaded)
            if best_station is None or not math.isfinite(best_single):
                continue
            loaded_work += best_loaded / self.speed + lifts
            longest_single = max(longest_single, best_single / self.speed + lifts)
            pallets_at[best_station] = pallets_at.get(best_station, 0) + 1
        for count in pallets_at.values():
            production = max(production, (count - 1) * (self.lift_up_s + self.production_delay_s) + self.lift_up_s)
        return max(loaded_work / len(self.vehicles), longest_single, production)

    def all_done(self):
        p = self.progress
        return p is not None and p.pending == 0 and p.active == 0 and p.done + p.undeliverable > 0

    def metrics(self):
        """Table III (WarehouseState::metrics): time_s is the last delivery, the vehicles' figures
        their last reports at or before it."""
        time_s = max((d["time"] for d in self.deliveries), default=self.now)
        distance = idle = waiting = 0.0
        n = len(self.vehicles)
        for v in self.vehicles.values():
            at = None
            for sample in v["samples"]:
                if sample[0] <= time_s:
                    at = sample
            if at is None:
                continue
            distance += at[1]
            if time_s > 0.0:
                idle += 100.0 * at[2] / time_s / n
                waiting += 100.0 * at[3] / time_s / n
        violations = sum(self.order_violations().values())
        ordered = max(self.ordered, len(self.missions))
        pallets = len(self.deliveries)
        return dict(distance_m=distance, time_s=time_s, pallets=pallets, pallets_ordered=ordered, idle_pct=idle,
                    waiting_pct=waiting, deadlocks=self.deadlocks, collisions=self.collisions, order_violations=violations,
                    lb_s=self.lower_bound(),
                    # The tight bound (a matching of the work, warehouse_model/lower_bound.h) is C++ only: as the
                    # run's warehouse_status computed it, if the bag has its figures.
                    lb_tight_s=getattr(getattr(self, "live_metrics", None), "lb_tight_s", float("nan")),
                    complete=(self.all_done() and pallets == ordered and self.collisions == 0 and violations == 0
                              and self.deadlocks == 0))


def metrics_line(m):
    """warehouse_model::metricsLine."""
    return ("distance_m=%.1f time_s=%.1f pallets=%d idle_pct=%.2f waiting_pct=%.2f deadlocks=%d collisions=%d "
            "order_violations=%d lb_s=%.1f lb_tight_s=%.1f" % (m["distance_m"], m["time_s"], m["pallets"],
                                                                m["idle_pct"], m["waiting_pct"], m["deadlocks"],
                                                                m["collisions"], m["order_violations"], m["lb_s"],
                                                                m.get("lb_tight_s", float("nan"))))


def read_bag(path, **sim):
    """The run of one bag: its input events applied in recorded order, plus the recorded floorplan
    grid and warehouse_status's live metrics if the bag has them."""
    import rosbag  # here, so the figures above can be used without ROS

    analysis = RunAnalysis(**sim)
    analysis.grid = None
    analysis.live_metrics = None
    wanted = INPUT_TOPICS + ["map", "status_metrics"]
    with rosbag.Bag(path) as bag:
        topics = [t for t in bag.get_type_and_topic_info().topics if t.lstrip("/") in wanted]
        for topic, message, _ in bag.read_messages(topics=topics):
            name = topic.lstrip("/")
            if name == "map":
                analysis.grid = message
            elif name == "status_metrics":
                analysis.live_metrics = message
            else:
                analysis.apply(name, message)
    if analysis.graph is None:
        raise ValueError("%s: no warehouse_graph message; record the run from its start" % path)
    return analysis
