#include "mission_planner/assignment_problem.h"

#include <algorithm>
#include <map>
#include <optional>

namespace mission_planner
{
namespace
{
using map_processing::NodeId;

void appendArcs(const map_processing::GraphPath& path, std::vector<map_processing::ArcId>& arcs)
{
  arcs.insert(arcs.end(), path.arcs.begin(), path.arcs.end());
}

}  // namespace

void weighPaces(std::vector<VehicleStatus>& vehicles)
{
  constexpr double kMinDriven = 30.0, kSlow = 1.5, kMaxPace = 4.0;
  std::vector<double> rates;
  for (const VehicleStatus& v : vehicles)
    if (v.driven_m >= kMinDriven)
      rates.push_back(v.moving_s / v.driven_m);
  if (rates.empty())
    return;
  // The lower median: of two vehicles, the faster is the usual one.
  const auto usual_at = rates.begin() + static_cast<std::ptrdiff_t>((rates.size() - 1) / 2);
  std::nth_element(rates.begin(), usual_at, rates.end());
  const double usual = *usual_at;
  for (VehicleStatus& v : vehicles)
  {
    const double pace = v.driven_m >= kMinDriven && usual > 0.0 ? v.moving_s / v.driven_m / usual : 1.0;
    v.pace = pace >= kSlow ? std::min(pace, kMaxPace) : 1.0;
  }
}

AssignmentProblem::AssignmentProblem(const map_processing::LaneGraph& graph, const MissionPlan& plan,
                                     std::vector<VehicleStatus> vehicles, std::vector<MissionId> missions,
                                     const TimeCosts* time, map_processing::PathCache* paths)
  : graph_(graph),
    plan_(plan),
    vehicles_(std::move(vehicles)),
    missions_(std::move(missions)),
    costs_(vehicles_.size(), missions_.size(), CostMatrix::kForbidden),
    routes_(vehicles_.size() * missions_.size())
{
  if (time)
    time_ = *time;
  // Time: drive at speed (slowed by the vehicle's pace), wait for the station to be free, lift, drive on, lower.
  const auto value = [&](double approach_m, double loaded_m, NodeId input, double pace, double& arrive_s)
  {
    if (!time)
      return (approach_m + loaded_m) * pace;
    arrive_s = approach_m * pace / time->speed;
    const auto busy = time->busy_s.find(input);
    if (busy != time->busy_s.end())
      arrive_s = std::max(arrive_s, busy->second);
    return arrive_s + time->lift_s + loaded_m * pace / time->speed + time->lift_s;
  };
  // One Dijkstra per vehicle start and per station involved, not per pair, and none for what an earlier problem
  // on the same graph has searched already.
  std::map<std::string, std::vector<NodeId>> loadings;
  for (NodeId id : graph.stations(map_processing::NodeKind::Loading))
    loadings[graph.node(id).pallet_type].push_back(id);
  std::optional<map_processing::PathCache> own;
  if (!paths)
    paths = &own.emplace(graph);
  const auto distances = [&](NodeId node) -> const std::vector<double>& { return paths->distancesFrom(node); };

  for (std::size_t k = 0; k < missions_.size(); ++k)
  {
    const Mission& mission = plan.missions.at(missions_[k]);
    const NodeId truck = graph.findStation(mission.truck);
    const auto candidates = loadings.find(mission.pallet_type);
    if (truck == map_processing::kNoNode || candidates == loadings.end())
      continue;
    for (std::size_t i = 0; i < vehicles_.size(); ++i)
    {
      if (vehicles_[i].from == map_processing::kNoNode)
        continue;
      const std::vector<double>& to_all = distances(vehicles_[i].from);
      PairRoute& best = routes_[i * missions_.size() + k];
      double best_cost = CostMatrix::kForbidden;
      for (NodeId input : candidates->second)
      {
        double arrive_s = 0.0;
        const double approach = vehicles_[i].remaining_m + to_all[input];
        const double cost = value(approach, distances(input)[truck], input, vehicles_[i].pace, arrive_s);
        if (cost < best_cost)
        {
          best_cost = cost;
          best.length = approach + distances(input)[truck];
          best.input = input;
          best.output = truck;
          best.arrive_s = arrive_s;
        }
      }
      if (best.input == map_processing::kNoNode)
        continue;
      appendArcs(paths->shortestPath(vehicles_[i].from, best.input), best.arcs);
      appendArcs(paths->shortestPath(best.input, truck), best.arcs);
      std::sort(best.arcs.begin(), best.arcs.end());
      best.arcs.erase(std::unique(best.arcs.begin(), best.arcs.end()), best.arcs.end());
      costs_(i, k) = best_cost;
    }
  }
}

double AssignmentProblem::overlap(const PairRoute& a, const PairRoute& b) const
{
  double shared = 0.0;
  auto x = a.arcs.begin();
  auto y = b.arcs.begin();
  while (x != a.arcs.end() && y != b.arcs.end())
  {
    if (*x < *y)
      ++x;
    else if (*y < *x)
      ++y;
    else
    {
      shared += graph_.arc(*x).length;
      ++x;
      ++y;
    }
  }
  return shared;
}

}  // namespace mission_planner
