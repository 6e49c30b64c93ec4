#include "task_scheduler/fleet_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace task_scheduler
{
namespace
{
using map_processing::NodeId;

}  // namespace

FleetPlanner::FleetPlanner(const MotionModel& motion, const TimedPlanner& planner, std::size_t orders,
                           std::size_t plans_max, unsigned seed)
  : motion_(motion), planner_(planner), orders_(std::max<std::size_t>(1, orders)), plans_max_(plans_max), seed_(seed)
{
}

PlannedRoute FleetPlanner::route(const PlanRequest& request, const TimedRoute& timed) const
{
  PlannedRoute out;
  out.vehicle = request.vehicle;
  out.path = timed.path;
  out.stages = routeGeometry(motion_.model(), timed.path);
  const std::vector<VisitTiming> timings = motion_.stageTimings(out.stages, request.start.heading, request.work);
  std::size_t enter = 0;
  for (std::size_t i = request.start.onArc() ? 0 : 1; i < out.stages.size(); ++i, ++enter)
    out.planned.push_back({out.stages[i].stage, timings[i], timed.enter.at(enter), true, timed.after.at(enter)});
  // When its work is done; a vehicle only going to park has none to be done.
  if (request.goals.size() > 1 && timed.goal_times.size() >= request.goals.size() - 1)
    out.done_at = timed.goal_times[request.goals.size() - 2];
  return out;
}

std::vector<VehicleIndex> parkingOwners(const FleetState& state)
{
  std::vector<VehicleIndex> owners(state.model().resources().size());
  for (ResourceId r = 0; r < owners.size(); ++r)
    owners[r] = state.parkingOwner(r);
  return owners;
}

std::vector<char> ownedByOthers(const std::vector<VehicleIndex>& owners, VehicleIndex self)
{
  std::vector<char> avoid(owners.size(), 0);
  for (ResourceId r = 0; r < owners.size(); ++r)
    avoid[r] = owners[r] != kNoVehicle && owners[r] != self ? 1 : 0;
  return avoid;
}

std::size_t FleetPlanner::ordersFor(std::size_t requests) const
{
  // Each order plans every request: a large re-plan tries fewer of them.
  if (plans_max_ == 0 || requests == 0)
    return orders_;
  return std::clamp<std::size_t>(plans_max_ / requests, 1, orders_);
}

std::optional<JointPlan> FleetPlanner::planInOrder(const PlanGraph& graph, const std::vector<const PlanRequest*>& order,
                                                   const std::vector<VehicleIndex>& owners, double now,
                                                   std::size_t& failed) const
{
  failed = kNone;
  JointPlan joint{{}, graph, 0.0, {}};
  // Until planned, each leaves what it holds when it is ready to: others waiting for it are predicted from then.
  std::vector<double> leave_at(graph.vehicleCount(), std::numeric_limits<double>::infinity());
  for (const PlanRequest* request : order)
  {
    joint.graph.dropPlanned(request->vehicle);
    leave_at[request->vehicle] = request->start.ready;
  }
  for (const PlanRequest* request : order)
  {
    const std::vector<char> avoid = ownedByOthers(owners, request->vehicle);
    const PlanGraph::Prediction predicted = joint.graph.predict(now, &leave_at);
    const std::optional<TimedRoute> timed =
      planner_.plan(joint.graph, predicted, request->vehicle, request->start, request->goals, avoid);
    PlannedRoute planned;
    if (timed)
      planned = route(*request, *timed);
    if (!timed || !joint.graph.commit(request->vehicle, planned.planned, predicted, false))
    {
      failed = joint.routes.size();
      return std::nullopt;
    }
    joint.score += planned.done_at;
    joint.routes.push_back(std::move(planned));
    leave_at[request->vehicle] = std::numeric_limits<double>::infinity();  // its chain says from now on
  }
  if (!joint.graph.check().empty())
    return std::nullopt;
  return joint;
}

std::optional<JointPlan> FleetPlanner::plan(const PlanGraph& graph, const std::vector<PlanRequest>& requests,
                                            const std::vector<VehicleIndex>& owners, double now) const
{
  std::vector<const PlanRequest*> order;
  for (const PlanRequest& request : requests)
    order.push_back(&request);
  std::stable_sort(order.begin(), order.end(),
                   [](const PlanRequest* a, const PlanRequest* b) { return a->rank < b->rank; });
  // The shuffles depend on the moment and who is planned only, never on how often the planner ran before: the
  // same situation gets the same plan (a run through ROS and TCP takes the batch run's decisions).
  std::uint64_t seed = seed_ ^ static_cast<std::uint64_t>(std::llround(now * 1000.0));
  for (const PlanRequest* request : order)
    seed = seed * 1000003u + request->vehicle + 1;
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed ^ (seed >> 32)));
  std::optional<JointPlan> best;
  const std::vector<const PlanRequest*> ranked = order;
  std::size_t failed = kNone, failed_ranked = kNone;
  const std::size_t orders = ordersFor(requests.size());
  for (std::size_t k = 0; k < orders; ++k)
  {
    if (k > 0)
    {
      if (order.size() < 2)
        break;
      std::shuffle(order.begin(), order.end(), rng);
    }
    std::optional<JointPlan> joint = planInOrder(graph, order, owners, now, failed);
    if (k == 0)
      failed_ranked = failed;
    if (joint && (!best || joint->score < best->score))
      best = std::move(joint);
  }
  // No order planned everyone: the ranked order is repaired. The request that could not be planned goes first; if
  // it cannot be planned even first, against only the vehicles not re-planned, no order would do, and it is left out
  // (its vehicle keeps its committed plan). One vehicle whose work cannot be fitted yet (its truck is another's rest
  // until that one moves on) used to fail every order, and the fleet kept plans gone stale: at 500 vehicles most
  // joint re-plans failed so.
  order = ranked;
  failed = failed_ranked;
  // Requests may also fail each other in turn: after as many moves to the front as there are requests, the one that
  // fails is left out wherever it is.
  std::vector<VehicleIndex> left_out;
  for (std::size_t moves = 0; !best && failed != kNone;)  // kNone: the whole graph's check failed, nothing to repair
  {
    if (failed == 0 || moves >= requests.size())
    {
      left_out.push_back(order[failed]->vehicle);
      order.erase(order.begin() + static_cast<std::ptrdiff_t>(failed));
    }
    else
    {
      std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(failed),
                  order.begin() + static_cast<std::ptrdiff_t>(failed) + 1);
      ++moves;
    }
    if (order.empty())
      return JointPlan{{}, graph, 0.0, left_out};
    best = planInOrder(graph, order, owners, now, failed);
  }
  if (best)
    best->left_out = std::move(left_out);
  return best;
}

}  // namespace task_scheduler
