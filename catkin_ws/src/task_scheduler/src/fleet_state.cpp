#include "task_scheduler/fleet_state.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace task_scheduler
{
namespace
{
std::uint32_t against(std::uint32_t total, std::uint32_t backward, Direction d)
{
  switch (d)
  {
    case Direction::Forward:
      return backward;
    case Direction::Backward:
      return total - backward;
    case Direction::None:
      break;
  }
  return 0;
}

void eraseOne(std::vector<VehicleIndex>& queue, VehicleIndex v)
{
  const auto it = std::find(queue.begin(), queue.end(), v);
  if (it != queue.end())
    queue.erase(it);
}

void appendNumber(std::string& out, std::uint32_t value)
{
  for (int shift = 0; shift < 32; shift += 8)
    out.push_back(static_cast<char>((value >> shift) & 0xffu));
}

}  // namespace

FleetState::FleetState(const ResourceModel& model)
  : model_(&model),
    occupancy_(model.resources().size(), 0),
    occupancy_backward_(model.resources().size(), 0),
    holders_(model.resources().size(), 0),
    holders_backward_(model.resources().size(), 0),
    arc_queue_(model.resources().size()),
    holder_queue_(model.resources().size()),
    parking_owner_(model.resources().size(), kNoVehicle)
{
}

VehicleIndex FleetState::addVehicle(ResourceId parking)
{
  if (parking >= model_->resources().size() || model_->isArc(parking))
    throw std::invalid_argument("FleetState::addVehicle: parking must be a node or cluster resource");
  if (parking_owner_[parking] != kNoVehicle)
    throw std::invalid_argument("FleetState::addVehicle: " + model_->describe(parking) +
                                " is already the parking of vehicle " + std::to_string(parking_owner_[parking]));
  if (occupancy_[parking] != 0)
    throw std::invalid_argument("FleetState::addVehicle: " + model_->describe(parking) + " is occupied");
  const VehicleIndex v = static_cast<VehicleIndex>(vehicles_.size());
  Vehicle vehicle;
  const Stage stage{parking, Direction::None};
  vehicle.route = std::make_shared<const std::vector<Stage>>(1, stage);
  vehicle.parking = parking;
  vehicles_.push_back(std::move(vehicle));
  parking_owner_[parking] = v;
  occupy(v, stage);
  hold(v, stage, false);
  return v;
}

std::uint32_t FleetState::occupancyAgainst(ResourceId r, Direction d) const
{
  return against(occupancy_[r], occupancy_backward_[r], d);
}

std::uint32_t FleetState::holdersAgainst(ResourceId r, Direction d) const
{
  return against(holders_[r], holders_backward_[r], d);
}

void FleetState::replaceRoute(VehicleIndex v, std::vector<Stage> stages)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (stages.empty() || stages.front() != currentStage(v))
    throw std::invalid_argument("FleetState::replaceRoute: a new route must start with the vehicle's current stage");
  if (stages.back() != Stage{parking(v), Direction::None})
    throw std::invalid_argument("FleetState::replaceRoute: a route must end at the vehicle's parking");
  for (std::size_t i = 0; i < stages.size(); ++i)
  {
    if (stages[i].resource >= model_->resources().size())
      throw std::invalid_argument("FleetState::replaceRoute: unknown resource");
    if (i > 0 && stages[i] == stages[i - 1])
      throw std::invalid_argument("FleetState::replaceRoute: consecutive stages must differ");
  }
  vehicle.route = std::make_shared<const std::vector<Stage>>(std::move(stages));
  vehicle.stage = 0;
}

void FleetState::retire(VehicleIndex v)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (vehicle.retired)
    return;
  vehicle.retired = true;
  vehicle.online = false;
  vehicle.blocked = false;
  const Stage current = currentStage(v);
  vehicle.route = std::make_shared<const std::vector<Stage>>(1, current);
  vehicle.stage = 0;
  parking_owner_[vehicle.parking] = kNoVehicle;
  if (vehicle.rest != kNoResource)
    parking_owner_[vehicle.rest] = kNoVehicle;
  vehicle.rest = kNoResource;
  vehicle.parking = current.resource;
  parking_owner_[current.resource] = v;
  // Its body covers the stage it came from for good: the safety tests, which reason on holders, must see that.
  if (vehicle.trailing)
  {
    hold(v, vehicle.trailing_stage, false);
    parking_owner_[vehicle.trailing_stage.resource] = v;
  }
}

void FleetState::restoreRoute(VehicleIndex v, const RouteMark& mark)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (!mark.route || mark.stage >= mark.route->size() || (*mark.route)[mark.stage] != currentStage(v))
    throw std::invalid_argument("FleetState::restoreRoute: the vehicle has moved since the mark");
  vehicle.route = mark.route;
  vehicle.stage = mark.stage;
  if (mark.rest != vehicle.rest)
    setRest(v, mark.rest == kNoResource ? vehicle.parking : mark.rest);
}

bool FleetState::mayRestAt(VehicleIndex v, ResourceId r, const ReplacedRoutes* replaced) const
{
  if (v >= vehicles_.size() || r >= model_->resources().size())
    return false;
  if (r == vehicles_[v].parking)
    return true;
  if (model_->isArc(r) || (parking_owner_[r] != kNoVehicle && parking_owner_[r] != v))
    return false;
  // Nobody else on it, in either view.
  const Vehicle& vehicle = vehicles_[v];
  const bool on = currentStage(v).resource == r || (vehicle.trailing && vehicle.trailing_stage.resource == r);
  if (occupancy_[r] != (on ? 1u : 0u) || holders_[r] != (currentStage(v).resource == r ? 1u : 0u))
    return false;
  // On no other vehicle's way.
  for (VehicleIndex u = 0; u < vehicles_.size(); ++u)
  {
    if (u == v)
      continue;
    const std::vector<Stage>* route = vehicles_[u].route.get();
    std::size_t from = vehicles_[u].stage;
    if (replaced != nullptr)
      for (const auto& [w, stages] : *replaced)
        if (w == u)
        {
          route = stages;
          from = 0;
        }
    if (std::any_of(route->begin() + static_cast<std::ptrdiff_t>(from), route->end(),
                    [r](const Stage& s) { return s.resource == r; }))
      return false;
  }
  return true;
}

void FleetState::setRest(VehicleIndex v, ResourceId r)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (r >= model_->resources().size() || model_->isArc(r) ||
      (r != vehicle.parking && parking_owner_[r] != kNoVehicle && parking_owner_[r] != v))
    throw std::invalid_argument(
      "FleetState::setRest: vehicle " + std::to_string(v) + " may not rest at " +
      (r < model_->resources().size() ? model_->describe(r) : std::string("an unknown resource")));
  if (vehicle.rest != kNoResource)
    parking_owner_[vehicle.rest] = kNoVehicle;
  vehicle.rest = r == vehicle.parking ? kNoResource : r;
  if (vehicle.rest != kNoResource)
    parking_owner_[vehicle.rest] = v;
}

Verdict FleetState::physicalCheck(VehicleIndex v) const
{
  const Vehicle& vehicle = vehicles_.at(v);
  if (!vehicle.online)
    return Verdict::Offline;
  if (vehicle.trailing)
    return Verdict::InTransition;
  if (done(v))
    return Verdict::RouteDone;
  const Stage& current = currentStage(v);
  if (model_->isArc(current.resource) && arc_queue_[current.resource].front() != v)
    return Verdict::NotFront;
  const Stage& next = route(v)[vehicle.stage + 1];
  if (occupancy_[next.resource] >= model_->resources()[next.resource].capacity)
    return Verdict::Occupied;
  if (occupancyAgainst(next.resource, next.direction) > 0)
    return Verdict::OppositeDirection;
  return Verdict::Granted;
}

void FleetState::enterNext(VehicleIndex v)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (vehicle.trailing)
    throw std::logic_error("FleetState::enterNext: vehicle " + std::to_string(v) + " is in transition");
  if (done(v))
    throw std::logic_error("FleetState::enterNext: vehicle " + std::to_string(v) + " is at the end of its route");
  vehicle.trailing = true;
  vehicle.trailing_stage = currentStage(v);
  step(v);
  occupy(v, currentStage(v));
}

void FleetState::clearPrevious(VehicleIndex v)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (!vehicle.trailing)
    throw std::logic_error("FleetState::clearPrevious: vehicle " + std::to_string(v) + " is not in transition");
  vacate(v, vehicle.trailing_stage);
  vehicle.trailing = false;
  vehicle.trailing_stage = Stage();
}

bool FleetState::canStepAlone(VehicleIndex v) const
{
  if (done(v))
    return false;
  const Stage& current = currentStage(v);
  if (model_->isArc(current.resource) && holder_queue_[current.resource].front() != v)
    return false;
  const Stage& next = route(v)[vehicles_[v].stage + 1];
  return holders_[next.resource] < model_->resources()[next.resource].capacity &&
         holdersAgainst(next.resource, next.direction) == 0;
}

void FleetState::step(VehicleIndex v)
{
  Vehicle& vehicle = vehicles_[v];
  unhold(v, currentStage(v));
  ++vehicle.stage;
  hold(v, currentStage(v), false);
}

void FleetState::unstep(VehicleIndex v)
{
  Vehicle& vehicle = vehicles_[v];
  unhold(v, currentStage(v));
  --vehicle.stage;
  // A step always leaves an arc from its front, so the way back is to the front.
  hold(v, currentStage(v), true);
}

std::string FleetState::key() const
{
  std::string out;
  out.reserve(vehicles_.size() * 3 + 16);
  for (const Vehicle& vehicle : vehicles_)
  {
    out.push_back(static_cast<char>(vehicle.stage & 0xffu));
    out.push_back(static_cast<char>((vehicle.stage >> 8) & 0xffu));
    out.push_back(static_cast<char>((vehicle.trailing ? 1 : 0) | (vehicle.online ? 2 : 0) | (vehicle.blocked ? 4 : 0)));
  }
  for (ResourceId r = 0; r < arc_queue_.size(); ++r)
  {
    if (arc_queue_[r].size() < 2 && holder_queue_[r].size() < 2)
      continue;
    appendNumber(out, r);
    for (VehicleIndex v : arc_queue_[r])
      appendNumber(out, v);
    out.push_back('|');
    for (VehicleIndex v : holder_queue_[r])
      appendNumber(out, v);
    out.push_back(';');
  }
  return out;
}

void FleetState::occupy(VehicleIndex v, const Stage& stage)
{
  ++occupancy_[stage.resource];
  if (stage.direction == Direction::Backward)
    ++occupancy_backward_[stage.resource];
  if (model_->isArc(stage.resource))
    arc_queue_[stage.resource].push_back(v);
}

void FleetState::vacate(VehicleIndex v, const Stage& stage)
{
  --occupancy_[stage.resource];
  if (stage.direction == Direction::Backward)
    --occupancy_backward_[stage.resource];
  if (model_->isArc(stage.resource))
    eraseOne(arc_queue_[stage.resource], v);
}

void FleetState::hold(VehicleIndex v, const Stage& stage, bool at_front)
{
  ++holders_[stage.resource];
  if (stage.direction == Direction::Backward)
    ++holders_backward_[stage.resource];
  if (model_->isArc(stage.resource))
  {
    auto& queue = holder_queue_[stage.resource];
    queue.insert(at_front ? queue.begin() : queue.end(), v);
  }
}

void FleetState::unhold(VehicleIndex v, const Stage& stage)
{
  --holders_[stage.resource];
  if (stage.direction == Direction::Backward)
    --holders_backward_[stage.resource];
  if (model_->isArc(stage.resource))
    eraseOne(holder_queue_[stage.resource], v);
}

}  // namespace task_scheduler
