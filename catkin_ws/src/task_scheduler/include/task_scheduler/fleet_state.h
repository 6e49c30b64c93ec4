#pragma once
/// Where every vehicle is in its route and what it holds: the state the supervisor decides on.
///
/// Each vehicle has a route of stages (resource_model.h) ending at its parking, a resource no other vehicle's route
/// uses, and a current stage. The parking is its dock (its home, its own for good), or a place it rests at instead
/// (setRest(): where its last work was, its own only while it is its parking). Moving on is two-phase, so that a
/// vehicle never loses a resource its body still covers:
/// - enterNext() (the grant) acquires one unit of the next stage's resource; the vehicle now holds both stages and
///   is in transition;
/// - clearPrevious() (the vehicle has physically left the previous stage) releases the previous one.
/// So every resource is counted twice over: physically (current and trailing stages: what collision freedom is
/// about) and as holders (current stages only: what the safety tests reason on, since a transition always
/// completes without needing anything new). Arcs keep first-in first-out queues in both views.
///
/// The step()/unstep() pair moves a vehicle in the holders' view only and undoes it exactly; safety tests use
/// them to try what-if sequences in place instead of copying the state.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "task_scheduler/resource_model.h"
#include "task_scheduler/verdict.h"

namespace task_scheduler
{
using VehicleIndex = std::uint32_t;
constexpr VehicleIndex kNoVehicle = std::numeric_limits<VehicleIndex>::max();

class FleetState
{
public:
  /// @param model must outlive the state (and its copies)
  explicit FleetState(const ResourceModel& model);

  /// The resources this state allocates.
  const ResourceModel& model() const { return *model_; }

  /// Adds an idle vehicle at its parking, which becomes its own: its route is the single parking stage.
  /// @throws std::invalid_argument if parking is not a node or cluster resource, is already a parking, or is
  ///         physically occupied
  VehicleIndex addVehicle(ResourceId parking);
  /// Number of vehicles; indices are 0..vehicleCount()-1.
  std::size_t vehicleCount() const { return vehicles_.size(); }

  /// The vehicle's route.
  const std::vector<Stage>& route(VehicleIndex v) const { return *vehicles_[v].route; }
  /// Index of the current stage in route(v).
  std::size_t stageIndex(VehicleIndex v) const { return vehicles_[v].stage; }
  /// The stage whose resource the vehicle holds (the newest one while in transition).
  const Stage& currentStage(VehicleIndex v) const { return route(v)[vehicles_[v].stage]; }
  /// Whether the vehicle is at the last stage of its route (its parking).
  bool done(VehicleIndex v) const { return vehicles_[v].stage + 1 == vehicles_[v].route->size(); }
  /// Whether the vehicle still physically holds the stage it came from.
  bool inTransition(VehicleIndex v) const { return vehicles_[v].trailing; }
  /// The stage it came from; meaningful while inTransition(v).
  const Stage& trailingStage(VehicleIndex v) const { return vehicles_[v].trailing_stage; }
  /// The vehicle's parking resource: where its route ends, its rest if it has one, else its home.
  ResourceId parking(VehicleIndex v) const
  {
    return vehicles_[v].rest != kNoResource ? vehicles_[v].rest : vehicles_[v].parking;
  }
  /// Its dock, its own for good (for a retired vehicle: where it stopped).
  ResourceId home(VehicleIndex v) const { return vehicles_[v].parking; }
  /// Routes about to replace the current ones of some vehicles (from their first stage), as mayRestAt() is to see.
  using ReplacedRoutes = std::vector<std::pair<VehicleIndex, const std::vector<Stage>*>>;
  /// Whether r may become v's rest now: its home, or a node or cluster resource that is not another vehicle's
  /// parking, that nobody else stands on and that no other vehicle's route passes from where it is (along its
  /// replaced route if it has one there).
  bool mayRestAt(VehicleIndex v, ResourceId r, const ReplacedRoutes* replaced = nullptr) const;
  /// Makes r the vehicle's parking in place of its home (r == home(v): the home again), its own from now on; the
  /// rest it had is given up. Its route must then be replaced by one ending at r. That r is free (mayRestAt()) is
  /// the caller's to check.
  /// @throws std::invalid_argument if r is an arc or another vehicle's parking
  void setRest(VehicleIndex v, ResourceId r);
  /// Offline vehicles keep what they hold and count as static obstacles.
  bool online(VehicleIndex v) const { return vehicles_[v].online; }
  /// Marks a vehicle online or offline.
  void setOnline(VehicleIndex v, bool online) { vehicles_[v].online = online; }
  /// Blocked vehicles cannot be shown to finish (an offline vehicle is in their way); they are held static.
  bool blocked(VehicleIndex v) const { return vehicles_[v].blocked; }
  /// Marks a vehicle blocked or not.
  void setBlocked(VehicleIndex v, bool blocked) { vehicles_[v].blocked = blocked; }
  /// A vehicle broken down for good: offline, route done where it stands (retire()).
  bool retired(VehicleIndex v) const { return vehicles_[v].retired; }
  /// The vehicle broke down for good: it goes offline and its route ends at the stage it holds, which becomes its
  /// parking in place of its dock; in transition it holds, for good and in both views, the stage it came from too.
  /// Both are its own (parkingOwner()): no other route may use them. Cannot be undone.
  void retire(VehicleIndex v);
  /// Whether safety tests must show the vehicle can finish: online, not blocked, route not done.
  bool candidate(VehicleIndex v) const { return online(v) && !blocked(v) && !done(v); }

  /// Vehicles physically on a resource (current and trailing stages).
  std::uint32_t occupancy(ResourceId r) const { return occupancy_[r]; }
  /// Of those, the ones travelling against d (arcs; 0 for Direction::None).
  std::uint32_t occupancyAgainst(ResourceId r, Direction d) const;
  /// Vehicles whose current stage is on the resource.
  std::uint32_t holders(ResourceId r) const { return holders_[r]; }
  /// Of those, the ones travelling against d (arcs; 0 for Direction::None).
  std::uint32_t holdersAgainst(ResourceId r, Direction d) const;
  /// Vehicles physically on an arc, front (first to leave) first; empty for nodes and clusters.
  const std::vector<VehicleIndex>& arcQueue(ResourceId r) const { return arc_queue_[r]; }
  /// Vehicles whose current stage is an arc, front first; empty for nodes and clusters.
  const std::vector<VehicleIndex>& holderQueue(ResourceId r) const { return holder_queue_[r]; }
  /// The vehicle a resource is the parking of, kNoVehicle if none.
  VehicleIndex parkingOwner(ResourceId r) const { return parking_owner_[r]; }

  /// A vehicle's route and place in it, to put back with restoreRoute().
  struct RouteMark
  {
    std::shared_ptr<const std::vector<Stage>> route;
    std::uint32_t stage = 0;
    ResourceId rest = kNoResource;
  };
  /// The vehicle's route, place in it and rest now.
  RouteMark routeMark(VehicleIndex v) const { return {vehicles_[v].route, vehicles_[v].stage, vehicles_[v].rest}; }
  /// Puts back a route and place taken by routeMark() while the vehicle has not moved (e.g. after trying a route).
  /// @throws std::invalid_argument if the vehicle's current stage differs from the mark's
  void restoreRoute(VehicleIndex v, const RouteMark& mark);

  /// Gives a vehicle a new route from where it is. Keeps a transition in progress.
  /// @throws std::invalid_argument unless stages start with the current stage and end at the vehicle's parking
  void replaceRoute(VehicleIndex v, std::vector<Stage> stages);

  /// Whether the next stage can physically be entered now: the vehicle is online, not in transition, not done,
  /// first on its arc, and the next resource has room with nobody travelling the other way. Granted or the reason.
  Verdict physicalCheck(VehicleIndex v) const;
  /// The grant: the vehicle acquires its next stage and is in transition. Only structural preconditions (not done,
  /// not in transition) are checked; room and direction are the caller's (physicalCheck) responsibility, so that
  /// illegal states can be built on purpose (invariant tests).
  /// @throws std::logic_error if the vehicle is done or in transition
  void enterNext(VehicleIndex v);
  /// The vehicle has left its previous stage, which it releases. @throws std::logic_error if not in transition
  void clearPrevious(VehicleIndex v);

  /// Whether, with every other vehicle where it is (holders' view), the vehicle could enter its next stage.
  bool canStepAlone(VehicleIndex v) const;
  /// Moves the vehicle to its next stage in the holders' view only. Requires canStepAlone(v).
  void step(VehicleIndex v);
  /// Exactly undoes the last step(v) (steps of several vehicles are undone in reverse order).
  void unstep(VehicleIndex v);

  /// Canonical encoding of every vehicle's position, flags and the arcs' queues (not the routes): equal keys,
  /// equal states, for the same routes.
  std::string key() const;

private:
  struct Vehicle
  {
    std::shared_ptr<const std::vector<Stage>> route;
    std::uint32_t stage = 0;
    bool trailing = false;
    Stage trailing_stage;
    ResourceId parking = kNoResource;  ///< its home
    ResourceId rest = kNoResource;     ///< where it rests instead, if anywhere
    bool online = true;
    bool blocked = false;
    bool retired = false;
  };

  void occupy(VehicleIndex v, const Stage& stage);
  void vacate(VehicleIndex v, const Stage& stage);
  void hold(VehicleIndex v, const Stage& stage, bool at_front);
  void unhold(VehicleIndex v, const Stage& stage);

  const ResourceModel* model_;
  std::vector<Vehicle> vehicles_;
  std::vector<std::uint32_t> occupancy_;
  std::vector<std::uint32_t> occupancy_backward_;
  std::vector<std::uint32_t> holders_;
  std::vector<std::uint32_t> holders_backward_;
  std::vector<std::vector<VehicleIndex>> arc_queue_;
  std::vector<std::vector<VehicleIndex>> holder_queue_;
  std::vector<VehicleIndex> parking_owner_;
};

}  // namespace task_scheduler
