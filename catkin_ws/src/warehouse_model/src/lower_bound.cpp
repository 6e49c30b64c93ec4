#include "warehouse_model/lower_bound.h"

#include <map_processing/spur.h>
#include <mission_planner/linear_assignment.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace warehouse_model
{
namespace
{
using map_processing::NodeId;
using map_processing::NodeKind;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Distances and the facts of the map the bound needs.
class Map
{
public:
  Map(const map_processing::LaneGraph& graph, const TimingModel& params) : graph_(graph), params_(params)
  {
    degree_.assign(graph.nodes().size(), 0);
    for (const map_processing::LaneArc& arc : graph.arcs())
      if (arc.from != arc.to)
      {
        ++degree_[arc.from];
        ++degree_[arc.to];
      }
  }

  /// Seconds to drive from a to b at nominal speed (no turning counted).
  double drive(NodeId a, NodeId b)
  {
    auto it = from_.find(a);
    if (it == from_.end())
      it = from_.emplace(a, graph_.distancesFrom(a)).first;
    return it->second[b] / params_.vehicle.speed;
  }
  /// Seconds of turning round that a visit of node forces: a dead end is left the way it was entered.
  double turnRound(NodeId node) const { return degree_[node] == 1 ? M_PI / params_.vehicle.yaw_rate : 0.0; }

private:
  const map_processing::LaneGraph& graph_;
  const TimingModel& params_;
  std::vector<std::size_t> degree_;
  std::map<NodeId, std::vector<double>> from_;
};

/// A mission as the bound sees it: the stations that can serve it and its truck.
struct Job
{
  std::vector<NodeId> stations;
  NodeId truck = map_processing::kNoNode;
};

}  // namespace

double TightBound::value() const
{
  return std::max({work_s, cul_de_sac_s, production_s});
}

TightBound tightTimeLowerBound(const map_processing::LaneGraph& graph, const mission_planner::MissionPlan& plan,
                               const TimingModel& params, std::size_t vehicles)
{
  TightBound out;
  Map map(graph, params);
  std::vector<NodeId> docks = graph.stations(NodeKind::Dock);
  if (vehicles == 0 || docks.empty())
    return out;
  docks.resize(std::min(docks.size(), vehicles));
  const std::size_t fleet = docks.size();

  std::map<std::string, std::vector<NodeId>> loading;
  for (NodeId id : graph.stations(NodeKind::Loading))
    loading[graph.node(id).pallet_type].push_back(id);
  std::vector<Job> jobs;
  for (const mission_planner::Mission& mission : plan.missions)
  {
    Job job;
    job.truck = graph.findStation(mission.truck);
    const auto type = loading.find(mission.pallet_type);
    if (job.truck == map_processing::kNoNode || type == loading.end())
      continue;
    for (NodeId s : type->second)
      if (std::isfinite(map.drive(s, job.truck)))
        job.stations.push_back(s);
    if (!job.stations.empty())
      jobs.push_back(job);
  }
  if (jobs.empty())
    return out;

  // From a place to the job done: to a station, lift, turn round if it is a dead end, to the truck, lower.
  const auto perform = [&](NodeId from, const Job& job)
  {
    double best = kInfinity;
    for (NodeId s : job.stations)
      best = std::min(best, map.drive(from, s) + params.vehicle.lift_up_s + map.turnRound(s) + map.drive(s, job.truck) +
                              params.vehicle.lift_down_s);
    return best;
  };

  // (a) Each job matched to where it starts: a vehicle's dock, or after another job at that job's truck.
  const std::size_t n = jobs.size();
  mission_planner::CostMatrix costs(n, fleet + n, mission_planner::CostMatrix::kForbidden);
  double longest = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    double from_dock = kInfinity;
    for (std::size_t d = 0; d < fleet; ++d)
    {
      costs(k, d) = perform(docks[d], jobs[k]);
      from_dock = std::min(from_dock, costs(k, d));
    }
    for (std::size_t j = 0; j < n; ++j)
      if (j != k)
        costs(k, fleet + j) = map.turnRound(jobs[j].truck) + perform(jobs[j].truck, jobs[k]);
    if (std::isfinite(from_dock))
      longest = std::max(longest, from_dock);
  }
  const mission_planner::AssignmentSolution matched = mission_planner::solveMunkres(costs);
  out.work_s = std::max(matched.total / static_cast<double>(fleet), longest);

  // Counts per loading type and per truck.
  std::map<std::string, std::size_t> per_type;
  std::map<NodeId, std::size_t> per_truck;
  for (const mission_planner::Mission& mission : plan.missions)
    if (graph.findStation(mission.truck) != map_processing::kNoNode && loading.count(mission.pallet_type))
    {
      ++per_type[mission.pallet_type];
      ++per_truck[graph.findStation(mission.truck)];
    }
  const auto earliest = [&](NodeId to)
  {
    double best = kInfinity;
    for (NodeId d : docks)
      best = std::min(best, map.drive(d, to));
    return best;
  };
  const auto nearestTruck = [&](NodeId from, const std::string& type)
  {
    double best = kInfinity;
    for (const mission_planner::Mission& mission : plan.missions)
      if (mission.pallet_type == type && graph.findStation(mission.truck) != map_processing::kNoNode)
        best = std::min(best, map.drive(from, graph.findStation(mission.truck)));
    return best;
  };

  // (b) Spurs, one vehicle at a time. A loading type served by several stations leaves at least its share to
  // one of them, which one unknown: the least bound over them holds.
  for (const auto& [type, count] : per_type)
  {
    const std::vector<NodeId>& stations = loading[type];
    const std::size_t share = (count + stations.size() - 1) / stations.size();
    double bound = kInfinity;
    for (NodeId s : stations)
    {
      const std::optional<map_processing::Spur> spur = map_processing::spurAt(graph, s);
      if (!spur)
      {
        bound = 0.0;  // that station can take them all without a spur's limit
        break;
      }
      const double visit = 2.0 * spur->length / params.vehicle.speed + params.vehicle.lift_up_s + map.turnRound(s);
      bound = std::min(bound, earliest(spur->mouth) + static_cast<double>(share) * visit +
                                nearestTruck(spur->mouth, type) + params.vehicle.lift_down_s);
    }
    if (std::isfinite(bound))
      out.cul_de_sac_s = std::max(out.cul_de_sac_s, bound);

    // (c) The station's pallets one after another: each appears production_delay after the last was taken.
    double produced = kInfinity;
    for (NodeId s : stations)
      produced = std::min(produced, earliest(s) + static_cast<double>(share) * params.vehicle.lift_up_s +
                                      static_cast<double>(share - 1) * params.production_delay_s + map.turnRound(s) +
                                      nearestTruck(s, type) + params.vehicle.lift_down_s);
    if (std::isfinite(produced))
      out.production_s = std::max(out.production_s, produced);
  }
  for (const auto& [truck, count] : per_truck)
  {
    const std::optional<map_processing::Spur> spur = map_processing::spurAt(graph, truck);
    if (!spur)
      continue;
    // The first pallet has to be fetched first; the last visit ends with its drop, not back at the mouth.
    double first = kInfinity;
    for (const Job& job : jobs)
      if (job.truck == truck)
        for (NodeId s : job.stations)
          first =
            std::min(first, earliest(s) + params.vehicle.lift_up_s + map.turnRound(s) + map.drive(s, spur->mouth));
    const double drive = spur->length / params.vehicle.speed;
    const double visit = 2.0 * drive + params.vehicle.lift_down_s + map.turnRound(truck);
    const double bound = first + static_cast<double>(count) * visit - drive - map.turnRound(truck);
    if (std::isfinite(bound))
      out.cul_de_sac_s = std::max(out.cul_de_sac_s, bound);
  }
  return out;
}

}  // namespace warehouse_model
