#pragma once
/// Truck orders over time, for lifelong runs: a seeded stream of orders arriving at random (a Poisson process),
/// each for a truck of the map, with pallet types of its loading stations, the way orders come to a warehouse
/// all day instead of one set at the start.
#include <string>
#include <vector>

#include "mission_planner/truck_order.h"

namespace map_processing
{
class LaneGraph;
}

namespace mission_planner
{
struct StreamParams
{
  double pallets_per_hour = 60.0;  ///< mean rate of pallets ordered
  double duration_s = 3600.0;      ///< orders arrive in [0, duration_s)
  int max_stops = 2;               ///< stops per order: 1..max_stops, equally likely
  int max_pallets_per_stop = 3;    ///< pallets per stop: 1..max_pallets_per_stop, equally likely
  unsigned seed = 1;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

struct TimedOrder
{
  double at = 0.0;  ///< s, when the order arrives
  TruckOrder order;
};

/// The stream on graph's trucks (Unloading stations) and pallet types (those of its Loading stations), in arrival
/// order. Orders arrive at exponential intervals of mean 3600 / (pallets_per_hour / mean pallets per order) s;
/// each names a truck and its stops' pallets uniformly at random; each order's source is "stream:<n>@<time>".
/// Deterministic for a seed. @throws std::invalid_argument on invalid params or a map without trucks or stations.
std::vector<TimedOrder> generateStream(const map_processing::LaneGraph& graph, const StreamParams& params);

}  // namespace mission_planner
