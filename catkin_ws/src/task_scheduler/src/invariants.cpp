#include "task_scheduler/invariants.h"

#include <algorithm>

namespace task_scheduler
{
namespace
{
std::string vehicleList(const std::vector<VehicleIndex>& vehicles)
{
  std::string text;
  for (std::size_t i = 0; i < vehicles.size(); ++i)
    text += (i == 0 ? "" : i + 1 == vehicles.size() ? " and " : ", ") + std::to_string(vehicles[i]);
  return text;
}

std::vector<VehicleIndex> sorted(std::vector<VehicleIndex> vehicles)
{
  std::sort(vehicles.begin(), vehicles.end());
  return vehicles;
}

}  // namespace

std::vector<std::string> invariantViolations(const FleetState& state)
{
  const ResourceModel& model = state.model();
  const std::size_t resource_count = model.resources().size();
  std::vector<std::vector<VehicleIndex>> on(resource_count);
  std::vector<std::vector<VehicleIndex>> holding(resource_count);
  std::vector<std::uint32_t> backward(resource_count, 0);
  std::vector<std::uint32_t> holding_backward(resource_count, 0);
  std::vector<std::string> violations;

  for (VehicleIndex v = 0; v < state.vehicleCount(); ++v)
  {
    const auto& route = state.route(v);
    // A retired vehicle's route ends where it broke down, on whatever stage it held.
    const bool parked = state.retired(v) ? route.size() == 1 && route.back().resource == state.parking(v)
                                         : !route.empty() && route.back() == Stage{state.parking(v), Direction::None};
    if (!parked)
      violations.push_back("vehicle " + std::to_string(v) + "'s route does not end at its parking");
    const Stage& current = state.currentStage(v);
    on[current.resource].push_back(v);
    holding[current.resource].push_back(v);
    if (current.direction == Direction::Backward)
    {
      ++backward[current.resource];
      ++holding_backward[current.resource];
    }
    if (state.inTransition(v))
    {
      const Stage& trailing = state.trailingStage(v);
      on[trailing.resource].push_back(v);
      if (trailing.direction == Direction::Backward)
        ++backward[trailing.resource];
      if (state.retired(v))
      {
        holding[trailing.resource].push_back(v);
        if (trailing.direction == Direction::Backward)
          ++holding_backward[trailing.resource];
      }
    }
  }

  for (ResourceId r = 0; r < resource_count; ++r)
  {
    const Resource& resource = model.resource(r);
    const auto count = static_cast<std::uint32_t>(on[r].size());
    if (resource.kind != ResourceKind::Arc && count > 1)
      violations.push_back(model.describe(r) + " holds vehicles " + vehicleList(on[r]));
    if (resource.kind == ResourceKind::Arc)
    {
      if (count > resource.capacity)
        violations.push_back(model.describe(r) + " holds " + std::to_string(count) + " vehicles (" +
                             vehicleList(on[r]) + "), capacity " + std::to_string(resource.capacity));
      if (resource.oneway && backward[r] > 0)
        violations.push_back("one-way " + model.describe(r) + " holds a vehicle travelling backwards");
      else if (backward[r] > 0 && backward[r] < count)
        violations.push_back(model.describe(r) + " holds vehicles travelling in opposite directions (" +
                             vehicleList(on[r]) + ")");
    }
    const VehicleIndex owner = state.parkingOwner(r);
    if (owner != kNoVehicle)
      for (VehicleIndex v : on[r])
        if (v != owner)
          violations.push_back("parking " + model.describe(r) + " of vehicle " + std::to_string(owner) +
                               " is held by vehicle " + std::to_string(v));

    if (state.occupancy(r) != count || state.occupancyAgainst(r, Direction::Forward) != backward[r] ||
        state.holders(r) != holding[r].size() || state.holdersAgainst(r, Direction::Forward) != holding_backward[r])
      violations.push_back("counts of " + model.describe(r) + " disagree with the vehicles' positions");
    if (resource.kind == ResourceKind::Arc &&
        (sorted(state.arcQueue(r)) != sorted(on[r]) || sorted(state.holderQueue(r)) != sorted(holding[r])))
      violations.push_back("queues of " + model.describe(r) + " disagree with the vehicles' positions");
  }
  return violations;
}

}  // namespace task_scheduler
