#include "mission_planner/order_stream.h"

#include <map_processing/lane_graph.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

namespace mission_planner
{
std::string StreamParams::validate() const
{
  // Written as !(x > 0) so that NaN fails too.
  if (!(pallets_per_hour > 0.0) || !std::isfinite(pallets_per_hour))
    return "pallets_per_hour: must be a positive finite number";
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    return "duration_s: must be a positive finite number of seconds";
  if (max_stops < 1 || max_stops > 100)
    return "max_stops: must be in [1, 100]";
  if (max_pallets_per_stop < 1 || max_pallets_per_stop > 100)
    return "max_pallets_per_stop: must be in [1, 100]";
  return "";
}

namespace
{
/// The map's trucks (in its order) and pallet types (sorted); throws if it has none of either.
std::pair<std::vector<std::string>, std::vector<std::string>> trucksAndTypes(const map_processing::LaneGraph& graph)
{
  std::vector<std::string> trucks;
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Unloading))
    trucks.push_back(graph.node(id).name);
  std::set<std::string> type_set;
  for (map_processing::NodeId id : graph.stations(map_processing::NodeKind::Loading))
    type_set.insert(graph.node(id).pallet_type);
  const std::vector<std::string> types(type_set.begin(), type_set.end());
  if (trucks.empty() || types.empty())
    throw std::invalid_argument("stream: the map has no truck (Unloading station) or no Loading station to order from");
  return {trucks, types};
}
}  // namespace

std::vector<TimedOrder> generateStream(const map_processing::LaneGraph& graph, const StreamParams& params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("stream: " + invalid);
  const auto [trucks, types] = trucksAndTypes(graph);

  const double pallets_per_order = 0.5 * (1 + params.max_stops) * 0.5 * (1 + params.max_pallets_per_stop);
  const double mean_interval_s = 3600.0 / (params.pallets_per_hour / pallets_per_order);
  std::mt19937 rng(params.seed);
  std::exponential_distribution<double> interval(1.0 / mean_interval_s);
  std::uniform_int_distribution<std::size_t> truck(0, trucks.size() - 1), type(0, types.size() - 1);
  std::uniform_int_distribution<int> stops(1, params.max_stops), pallets(1, params.max_pallets_per_stop);
  std::vector<TimedOrder> stream;
  for (double t = interval(rng); t < params.duration_s; t += interval(rng))
  {
    TimedOrder timed;
    timed.at = t;
    TruckOrder& order = timed.order;
    order.truck = trucks[truck(rng)];
    order.file = "stream:" + std::to_string(stream.size() + 1) + "@" + std::to_string(static_cast<long>(t)) + "s";
    const int n = stops(rng);
    for (int s = 1; s <= n; ++s)
    {
      TruckStop stop;
      stop.id = s;
      std::map<std::string, int> counts;
      for (int k = pallets(rng); k > 0; --k)
        ++counts[types[type(rng)]];
      for (const auto& [pallet_type, quantity] : counts)
        stop.pallets.push_back({pallet_type, quantity, 0});
      order.stops.push_back(stop);
    }
    stream.push_back(timed);
  }
  return stream;
}

std::string TaskStreamParams::validate() const
{
  if (tasks < 1 || tasks > 1000000)
    return "tasks: must be in [1, 1000000]";
  if (!(per_step > 0.0) || !std::isfinite(per_step))
    return "per_step: must be a positive finite number of tasks per step";
  if (!(step_s > 0.0) || !std::isfinite(step_s))
    return "step_s: must be a positive finite number of seconds";
  return "";
}

std::vector<TimedOrder> generateTaskStream(const map_processing::LaneGraph& graph, const TaskStreamParams& params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("task stream: " + invalid);
  const auto [trucks, types] = trucksAndTypes(graph);
  std::mt19937 rng(params.seed);
  std::uniform_int_distribution<std::size_t> truck(0, trucks.size() - 1), type(0, types.size() - 1);
  std::vector<TimedOrder> stream;
  for (int k = 0; k < params.tasks; ++k)
  {
    const long step = static_cast<long>(std::floor(k / params.per_step + 1e-9));
    TimedOrder timed;
    timed.at = static_cast<double>(step) * params.step_s;
    timed.order.truck = trucks[truck(rng)];
    timed.order.file = "task:" + std::to_string(k + 1) + "@" + std::to_string(step);
    TruckStop stop;
    stop.id = 1;
    stop.pallets.push_back({types[type(rng)], 1, 0});
    timed.order.stops.push_back(stop);
    stream.push_back(timed);
  }
  return stream;
}

}  // namespace mission_planner
