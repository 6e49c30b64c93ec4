#pragma once
/// Where a vehicle drives for each stage of its route: the polylines behind the supervisor's stages,
/// and the points on an arc where it leaves a node's zone and where it queues for the next node.
#include <memory>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/arc_spacing.h"
#include "task_scheduler/conflict_zones.h"
#include "task_scheduler/resource_model.h"

namespace task_scheduler
{
/// The geometry of one route stage.
struct StageGeometry
{
  Stage stage;
  map_processing::NodeId entry = map_processing::kNoNode;  ///< node the stage is entered at
  map_processing::NodeId exit = map_processing::kNoNode;   ///< node it is left at
  map_processing::Polyline points;                         ///< entry to exit (one point for a single node)
  double length = 0.0;
  /// The lane nodes the stage passes, in order, with their arc length along points (a node stage
  /// has one; a cluster may have several, e.g. a station and its junction).
  std::vector<map_processing::NodeId> nodes;
  std::vector<double> node_s;
};

/// The stages of path (as ResourceModel::stages() makes them) with their polylines.
/// @throws std::invalid_argument as ResourceModel::stages()
std::vector<StageGeometry> routeGeometry(const ResourceModel& model, const map_processing::GraphPath& path);

/// The part of a polyline between arc lengths from and to (clamped to [0, length]).
map_processing::Polyline slice(const map_processing::Polyline& line, double from, double to);

/// Where vehicles may stop on arcs. Each arc end gets a hold distance: a vehicle stopped that far
/// from the node (or cluster) is clear of anything on it and of vehicles entering or leaving it by
/// its other arcs, however sharply the arcs meet (conflict_zones.h works them out from the
/// footprints). Arcs too short to stop on clear of both ends must belong to the cluster of their
/// ends or to an endpoint (buildPhysicalModel does that).
class ArcHolds
{
public:
  /// Holds grown for the model's resources as they are.
  ArcHolds(const ResourceModel& model, const ArcSpacing& spacing);
  /// Holds given per arc (hold_from at arc.from, hold_to at arc.to), e.g. a ZoneLayout's.
  /// @throws std::invalid_argument if there is not one of each per arc
  ArcHolds(const ResourceModel& model, const ArcSpacing& spacing, std::vector<double> hold_from,
           std::vector<double> hold_to);

  /// Distance from end along arc within which a stopped vehicle would be in end's way.
  double hold(map_processing::ArcId arc, map_processing::NodeId end) const;
  /// Whether no vehicle can stop on the arc clear of both ends.
  bool tooShort(map_processing::ArcId arc) const;
  /// Vehicles that can queue on the arc, one behind the other, clear of both ends and of its sharp bends
  /// (>= 1); beyond a sharp bend one only.
  std::size_t slots(map_processing::ArcId arc) const;
  /// Arc lengths along line of its sharp bends: where its heading turns by more than 45 degrees (vehicles turn
  /// in place there; a follower's bumper does not see round it).
  static std::vector<double> sharpBends(const map_processing::Polyline& line);
  /// Arc length from `from` at which the vehicle k-th in the queue (0 = front) waits for the other end.
  double holdPoint(map_processing::ArcId arc, map_processing::NodeId from, std::size_t k) const;
  /// Arc length from `from` at which a vehicle leaving `from` is out of its way.
  double clearPoint(map_processing::ArcId arc, map_processing::NodeId from) const { return hold(arc, from); }

private:
  /// Queue places of vehicles travelling the arc from `from`, front first, as arc length from `from`.
  const std::vector<double>& queue(map_processing::ArcId arc, map_processing::NodeId from) const;
  void placeQueues();

  const ResourceModel& model_;
  ArcSpacing spacing_;
  std::vector<double> hold_from_, hold_to_;                          ///< per arc
  std::vector<std::vector<double>> queue_forward_, queue_backward_;  ///< per arc
};

/// The resources for vehicles of this size on graph, from their footprints (conflict_zones.h): what
/// vehicles in two resources could cover at once keeps the clearance apart, an endpoint's short spur
/// belongs to the endpoint, and arc capacities never exceed the vehicles that fit between the holds.
struct PhysicalModel
{
  std::unique_ptr<ResourceModel> model;
  std::unique_ptr<ArcHolds> holds;
  /// Per node: whether a vehicle may leave by the arc it came by. Routes must not turn back where it may
  /// not (a through node whose turn would sweep a neighbour's footprint, e.g. a dock on a short spur).
  std::vector<char> turn_back;
  /// Endpoints that share a resource with a through node or another endpoint, with the room missing.
  std::vector<CrampedEndpoint> cramped;

  bool mayTurnBack(map_processing::NodeId node) const { return turn_back.empty() || turn_back.at(node) != 0; }
};
PhysicalModel buildPhysicalModel(const map_processing::LaneGraph& graph, const ArcSpacing& spacing);

}  // namespace task_scheduler
