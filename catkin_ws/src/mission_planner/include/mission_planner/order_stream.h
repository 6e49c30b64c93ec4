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

/// A MAPD-style task stream (the MAPF literature's pickup and delivery, pibt2's "task frequency"): `tasks` tasks,
/// `per_step` of them issued at every step (the time to cross one cell at nominal speed), each a single pallet from a
/// loading station drawn uniformly (its type) to a truck drawn uniformly. On a grid imported from MovingAI
/// (map_processing movingai.h) every pickup cell has a type of its own, so a task goes from one cell to another.
struct TaskStreamParams
{
  int tasks = 500;
  double per_step = 10.0;  ///< tasks issued per step; fractions carry over (0.5: one every other step)
  double step_s = 3.0;     ///< s per step: a cell's length over the speed
  unsigned seed = 1;

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Task k arrives at step floor(k / per_step), in task order; its source is "task:<k + 1>@<step>".
/// Deterministic for a seed. @throws std::invalid_argument on invalid params or a map without trucks or stations.
std::vector<TimedOrder> generateTaskStream(const map_processing::LaneGraph& graph, const TaskStreamParams& params);

}  // namespace mission_planner
