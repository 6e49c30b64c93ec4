#include "task_scheduler/timed_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

namespace task_scheduler
{
namespace
{
using map_processing::ArcId;
using map_processing::NodeId;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr ArcId kNoArc = std::numeric_limits<ArcId>::max();
constexpr std::uint32_t kCurrent = std::numeric_limits<std::uint32_t>::max();  ///< the interval of the stage held

/// A place in a node's or cluster's order: between the visit before (which must have left) and the one after
/// (which must not be kept waiting).
struct Interval
{
  double start = -kInfinity;
  double end = kInfinity;
  VisitId after = kNoVisit;  ///< the visit it comes behind
};

/// A place in an arc's order for one direction.
struct Window
{
  double enter_lo = -kInfinity;  ///< enter after this
  double enter_hi = kInfinity;   ///< and before this
  double front_lo = -kInfinity;  ///< ask for the next node after this (the one ahead has left)
  double exit_hi = kInfinity;    ///< be off the arc by this
  VisitId after = kNoVisit;      ///< the visit it comes behind
};

/// The others' visits of a resource in its order, with their predicted times.
struct Other
{
  VisitId visit = kNoVisit;
  Direction direction = Direction::None;
  bool entered = false;
  double enter = 0.0, ask = kInfinity, exit = kInfinity;  ///< ask: when it enters its next stage
};

class Reservations
{
public:
  /// slack: how late a planned visit may keep a later one waiting (predictions are not exact).
  Reservations(const PlanGraph& graph, const PlanGraph::Prediction& predicted, VehicleIndex v, double headway,
               double slack)
    : graph_(graph), predicted_(predicted), v_(v), headway_(headway), slack_(slack), waiting_(graph.waitingFor(v))
  {
  }

  /// leaving: the way out of the stage held, where v cannot come behind a visit that waits for it to leave.
  const std::vector<Interval>& intervals(ResourceId r, bool leaving)
  {
    const std::uint64_t key = 2 * static_cast<std::uint64_t>(r) + (leaving ? 1 : 0);
    auto it = intervals_.find(key);
    if (it != intervals_.end())
      return it->second;
    const std::vector<Other> others = collect(r);
    std::vector<Interval> out;
    std::size_t first = 0;
    for (std::size_t k = 0; k < others.size(); ++k)
      if (others[k].entered)
        first = k + 1;
    for (std::size_t p = first; p <= others.size() && (p == 0 || !leaving || !waiting_[others[p - 1].visit]); ++p)
    {
      Interval interval;
      if (p > 0)
      {
        interval.start = others[p - 1].exit;
        interval.after = others[p - 1].visit;
      }
      if (p < others.size())
        interval.end = others[p].enter + slack_;
      if (interval.start < interval.end)
        out.push_back(interval);
    }
    return intervals_.emplace(key, std::move(out)).first->second;
  }

  /// When the visit after v's own current one on r that needs it gone is predicted to enter: v must be gone by
  /// then. On an arc, one following it the same way does not.
  double leaveBy(ResourceId r) const
  {
    bool behind = false;
    Direction own = Direction::None;
    for (VisitId x : graph_.queue(r))
    {
      if (graph_.vehicleOf(x) == v_)
      {
        behind = graph_.enteredVisit(x);
        own = graph_.stageOf(x).direction;
      }
      else if (behind && (own == Direction::None || graph_.stageOf(x).direction != own))
        return predicted_.enter[x] + slack_;
    }
    return kInfinity;
  }

  const std::vector<Window>& windows(ResourceId r, Direction d, bool leaving)
  {
    const std::uint64_t key = 4 * static_cast<std::uint64_t>(r) + (d == Direction::Forward ? 1 : 0) + (leaving ? 2 : 0);
    auto it = windows_.find(key);
    if (it != windows_.end())
      return it->second;
    const std::vector<Other> others = collect(r);
    const std::uint32_t capacity = graph_.model().resource(r).capacity;
    // Same-direction run lengths: whether the c visits ending at k all travel d.
    const auto runOf = [&](std::size_t from, std::size_t count)
    {
      for (std::size_t k = from; k < from + count; ++k)
        if (k >= others.size() || others[k].direction != d)
          return false;
      return true;
    };
    std::vector<Window> out;
    std::size_t first = 0;
    for (std::size_t k = 0; k < others.size(); ++k)
      if (others[k].entered)
        first = k + 1;
    for (std::size_t p = first; p <= others.size() && (p == 0 || !leaving || !waiting_[others[p - 1].visit]); ++p)
    {
      Window w;
      if (p > 0)
      {
        const Other& before = others[p - 1];
        w.after = before.visit;
        if (before.direction == d)
        {
          w.enter_lo = before.enter + headway_;
          w.front_lo = before.exit + headway_;
          if (p >= capacity && runOf(p - capacity, capacity))
            w.enter_lo = std::max(w.enter_lo, others[p - capacity].exit);
        }
        else
          w.enter_lo = w.front_lo = before.exit;
      }
      if (p < others.size())
      {
        const Other& after = others[p];
        if (after.direction == d)
        {
          w.enter_hi = after.enter - headway_ + slack_;
          w.exit_hi = after.ask - headway_ + slack_;
          // The one `capacity` places behind enters only once this one has left.
          if (runOf(p, capacity))
            w.exit_hi = std::min(w.exit_hi, others[p + capacity - 1].enter + slack_);
        }
        else
          w.exit_hi = after.enter + slack_;
      }
      if (w.enter_lo < w.enter_hi && w.enter_lo < w.exit_hi)
        out.push_back(w);
    }
    return windows_.emplace(key, std::move(out)).first->second;
  }

private:
  std::vector<Other> collect(ResourceId r) const
  {
    std::vector<Other> others;
    for (VisitId x : graph_.queue(r))
    {
      if (graph_.vehicleOf(x) == v_)
        continue;  // v's own plan is being replaced, and what it holds it leaves before coming back
      Other o;
      o.visit = x;
      o.direction = graph_.stageOf(x).direction;
      o.entered = graph_.enteredVisit(x);
      o.enter = predicted_.enter[x];
      o.exit = predicted_.exit[x];
      const VisitId next = graph_.next(x);
      o.ask = next == kNoVisit ? kInfinity : predicted_.enter[next];
      others.push_back(o);
    }
    return others;
  }

  const PlanGraph& graph_;
  const PlanGraph::Prediction& predicted_;
  VehicleIndex v_;
  double headway_;
  double slack_;
  /// Visits that wait for v to leave where it is: it cannot come behind them.
  std::vector<char> waiting_;
  std::unordered_map<std::uint64_t, std::vector<Interval>> intervals_;
  std::unordered_map<std::uint64_t, std::vector<Window>> windows_;
};

struct Label
{
  NodeId node = map_processing::kNoNode;
  ArcId in_arc = kNoArc;   ///< the arc it arrived by (kNoArc at the start)
  std::uint32_t goal = 0;  ///< goals reached
  std::uint32_t interval = kCurrent;
  double time = 0.0;  ///< at the node, ready to leave
  double heading = 0.0;
  double interval_end = kInfinity;  ///< it must have left the node's resource by then
  std::int32_t parent = -1;
  bool leaving = true;            ///< still to leave the stage held: it cannot come behind visits that wait for that
  double grants[2] = {0.0, 0.0};  ///< stages entered on the way from the parent: arc and node, or just one
  VisitId behind[2] = {kNoVisit, kNoVisit};  ///< and the visits they are placed behind
  std::uint8_t grant_count = 0;
};

/// A search state: labels of one state compete on arrival time.
struct StateKey
{
  NodeId node;
  ArcId in_arc;
  std::uint32_t goal;
  std::uint32_t interval;
  bool operator==(const StateKey& o) const
  {
    return node == o.node && in_arc == o.in_arc && goal == o.goal && interval == o.interval;
  }
};

struct StateKeyHash
{
  std::size_t operator()(const StateKey& k) const
  {
    std::uint64_t h = k.node;
    h = h * 0x9E3779B97F4A7C15ull + k.in_arc;
    h = h * 0x9E3779B97F4A7C15ull + k.goal;
    h = h * 0x9E3779B97F4A7C15ull + k.interval;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

TimedPlanner::TimedPlanner(const MotionModel& motion, double headway_s, double slack_s, std::size_t max_expansions)
  : motion_(motion), headway_s_(headway_s), slack_s_(slack_s), max_expansions_(max_expansions)
{
}

const std::vector<double>& TimedPlanner::distancesTo(NodeId node) const
{
  auto it = to_.find(node);
  if (it != to_.end())
    return it->second;
  // Dijkstra from node against the direction of travel.
  const map_processing::LaneGraph& graph = motion_.model().graph();
  std::vector<std::vector<std::pair<NodeId, double>>> incoming(graph.nodes().size());
  for (const map_processing::LaneArc& arc : graph.arcs())
  {
    incoming[arc.to].emplace_back(arc.from, arc.length);
    if (!arc.oneway)
      incoming[arc.from].emplace_back(arc.to, arc.length);
  }
  std::vector<double> dist(graph.nodes().size(), kInfinity);
  using Item = std::pair<double, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[node] = 0.0;
  open.push({0.0, node});
  while (!open.empty())
  {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n])
      continue;
    for (const auto& [m, length] : incoming[n])
      if (d + length < dist[m])
      {
        dist[m] = d + length;
        open.push({dist[m], m});
      }
  }
  return to_.emplace(node, std::move(dist)).first->second;
}

std::optional<TimedRoute> TimedPlanner::plan(const PlanGraph& graph, const PlanGraph::Prediction& predicted,
                                             VehicleIndex v, const RouteStart& start,
                                             const std::vector<RouteGoal>& goals, const std::vector<char>& avoid) const
{
  last_expansions_ = 0;
  if (goals.empty())
    return std::nullopt;
  const ResourceModel& model = motion_.model();
  // A goal it may not enter is never reached: said at once, not after a search of everything reachable (a vehicle
  // whose truck is another's rest asked again and again in a large fleet).
  for (const RouteGoal& goal : goals)
    if (goal.node != start.node && avoid[model.nodeResource(goal.node)])
      return std::nullopt;
  const map_processing::LaneGraph& lanes = model.graph();
  const double speed = motion_.params().speed;
  Reservations reserved(graph, predicted, v, headway_s_, slack_s_);

  // Heuristic: straight on to the goals at speed, working at each.
  std::vector<const std::vector<double>*> to_goal;
  std::vector<double> rest(goals.size() + 1, 0.0);  // rest[k]: time from goal k-1 through the remaining goals
  for (const RouteGoal& goal : goals)
    to_goal.push_back(&distancesTo(goal.node));
  for (std::size_t k = goals.size(); k-- > 0;)
  {
    rest[k] = rest[k + 1] + goals[k].dwell;
    if (k + 1 < goals.size())
      rest[k] += (*to_goal[k + 1])[goals[k].node] / speed;
  }
  const auto estimate = [&](NodeId node, std::uint32_t goal)
  { return goal >= goals.size() ? 0.0 : (*to_goal[goal])[node] / speed + rest[goal]; };

  std::vector<Label> labels;
  using Open = std::pair<double, std::int32_t>;
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  std::unordered_map<StateKey, double, StateKeyHash> best;
  const auto keyOf = [](const Label& l) { return StateKey{l.node, l.in_arc, l.goal, l.interval}; };
  // Arriving at a node: work at the goals it is, in order.
  const auto push = [&](Label l)
  {
    while (l.goal < goals.size() && goals[l.goal].node == l.node && l.goal + 1 < goals.size())
    {
      l.time += goals[l.goal].dwell;
      ++l.goal;
    }
    if (l.goal + 1 == goals.size() && goals[l.goal].node == l.node)
      l.goal = static_cast<std::uint32_t>(goals.size());  // at the parking: done if it may stay
    if (!std::isfinite(estimate(l.node, l.goal)) || l.time >= l.interval_end)
      return;
    const StateKey key = keyOf(l);
    const auto it = best.find(key);
    if (it != best.end() && it->second <= l.time)
      return;
    best[key] = l.time;
    labels.push_back(l);
    open.push({l.time + estimate(l.node, l.goal), static_cast<std::int32_t>(labels.size() - 1)});
  };

  if (!start.onArc())
  {
    Label first;
    first.node = start.node;
    first.time = start.ready;
    first.heading = start.heading;
    first.in_arc = start.came_by;
    first.interval_end = reserved.leaveBy(model.nodeResource(start.node));
    push(first);
  }
  else
  {
    // On its arc: the first stage to enter is the node's, and the arc must be left before the next on it needs it.
    const NodeId from = lanes.otherEnd(start.arc, start.node);
    const double hold = motion_.hold(start.arc, start.node) / speed;
    const double off_by = reserved.leaveBy(model.arcResource(start.arc));
    const std::vector<Interval>& at_node = reserved.intervals(model.nodeResource(start.node), true);
    for (std::uint32_t q = 0; q < at_node.size(); ++q)
    {
      const double enter_node = std::max(start.ready, at_node[q].start);
      if (enter_node + hold > off_by)
        break;
      Label first;
      first.node = start.node;
      first.in_arc = start.arc;
      first.heading = motion_.endHeading(start.arc, from);
      first.interval = q;
      first.interval_end = at_node[q].end;
      first.time = enter_node + hold;
      first.leaving = false;
      first.grants[0] = enter_node;
      first.behind[0] = at_node[q].after;
      first.grant_count = 1;
      push(first);
    }
  }

  std::int32_t found = -1;
  while (!open.empty() && last_expansions_ < max_expansions_)
  {
    const std::int32_t index = open.top().second;
    open.pop();
    const Label label = labels[static_cast<std::size_t>(index)];
    if (best[keyOf(label)] < label.time)
      continue;
    ++last_expansions_;
    if (label.goal == goals.size())
    {
      if (std::isinf(label.interval_end))
      {
        found = index;
        break;
      }
      continue;  // cannot stay: somebody else is to come here
    }
    const NodeId n = label.node;
    const ResourceId here = model.nodeResource(n);
    const bool may_turn_back = turn_back_.empty() || turn_back_.at(n) != 0;
    for (ArcId a : lanes.outArcs(n))
    {
      if (!may_turn_back && a == label.in_arc)
        continue;
      const NodeId m = lanes.otherEnd(a, n);
      const ResourceId arc_resource = model.arcResource(a);
      const ResourceId there = model.nodeResource(m);
      if (avoid[there] || avoid[arc_resource])
        continue;
      // A station, truck or dock at a dead end is a place of work, not a place to wait in: entered only as the
      // next goal (on a through lane it is passed like any node).
      if (lanes.deadEndStation(m) && m != start.node && (label.goal >= goals.size() || goals[label.goal].node != m))
        continue;
      const double turning = motion_.turn(label.heading, motion_.startHeading(a, n));
      Label next;
      next.node = m;
      next.in_arc = a;
      next.goal = label.goal;
      next.heading = motion_.endHeading(a, n);
      next.parent = index;
      next.leaving = false;
      if (arc_resource == here && there == here)
      {
        // Inside the cluster held: no new resource.
        next.interval = label.interval;
        next.interval_end = label.interval_end;
        next.leaving = label.leaving;
        next.time = label.time + turning + motion_.driveTime(a, n);
        push(next);
        continue;
      }
      if (model.isArc(arc_resource))
      {
        const Direction d = model.arcStage(a, n).direction;
        const double hold = motion_.hold(a, m) / speed;
        const double leave_here = turning + motion_.hold(a, n) / speed;  // from the arc's grant to n released
        const double to_hold = turning + std::max(0.0, motion_.driveTime(a, n) - hold);
        const double deadline = label.interval_end - leave_here;
        const std::vector<Interval>& at_m = reserved.intervals(there, label.leaving);
        for (const Window& w : reserved.windows(arc_resource, d, label.leaving))
        {
          const double enter_arc = std::max(label.time, w.enter_lo);
          if (enter_arc > std::min(w.enter_hi, deadline))
            continue;
          const double ask = std::max(enter_arc + to_hold, w.front_lo);
          for (std::uint32_t q = 0; q < at_m.size(); ++q)
          {
            if (at_m[q].end <= ask)
              continue;
            const double enter_node = std::max(ask, at_m[q].start);
            if (enter_node + hold > w.exit_hi)
              break;
            next.interval = q;
            next.interval_end = at_m[q].end;
            next.time = enter_node + hold;
            next.grants[0] = enter_arc;
            next.grants[1] = enter_node;
            next.behind[0] = w.after;
            next.behind[1] = at_m[q].after;
            next.grant_count = 2;
            push(next);
          }
        }
        continue;
      }
      // Straight into another cluster along one of its arcs, or out of an endpoint along the spur it owns.
      const double leave_here = turning + std::min(lanes.arc(a).length, model.mergeDistance()) / speed;
      const std::vector<Interval>& at_m = reserved.intervals(there, label.leaving);
      for (std::uint32_t q = 0; q < at_m.size(); ++q)
      {
        const double enter_node = std::max(label.time, at_m[q].start);
        if (enter_node > label.interval_end - leave_here)
          break;
        next.interval = q;
        next.interval_end = at_m[q].end;
        next.time = enter_node + turning + motion_.driveTime(a, n);
        next.grants[0] = enter_node;
        next.behind[0] = at_m[q].after;
        next.grant_count = 1;
        push(next);
      }
    }
  }
  if (found < 0)
    return std::nullopt;

  std::vector<const Label*> trail;
  for (std::int32_t k = found; k >= 0; k = labels[static_cast<std::size_t>(k)].parent)
    trail.push_back(&labels[static_cast<std::size_t>(k)]);
  std::reverse(trail.begin(), trail.end());
  TimedRoute route;
  route.path.length = 0.0;
  std::uint32_t goals_done = 0;
  for (const Label* l : trail)
  {
    for (; goals_done < l->goal; ++goals_done)
      route.goal_times.push_back(l->time);
    route.path.nodes.push_back(l->node);
    if (l->in_arc != kNoArc && l != trail.front())
    {
      route.path.arcs.push_back(l->in_arc);
      route.path.length += lanes.arc(l->in_arc).length;
    }
    for (std::uint8_t g = 0; g < l->grant_count; ++g)
    {
      route.enter.push_back(l->grants[g]);
      route.after.push_back(l->behind[g]);
    }
  }
  route.arrival = trail.back()->time;
  return route;
}

}  // namespace task_scheduler
