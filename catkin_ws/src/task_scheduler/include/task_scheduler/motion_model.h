#pragma once
/// How long a vehicle takes to drive the lane graph, as the simulators drive it: straight at nominal speed,
/// turning in place wherever the heading changes (warehousim's model; the planner's costs), and what that makes of
/// each stage of a route: when the vehicle asks for the next stage and when it has left the last one.
#include <map>
#include <vector>

#include "map_processing/lane_graph.h"
#include "task_scheduler/plan_graph.h"
#include "task_scheduler/resource_model.h"
#include "task_scheduler/route_geometry.h"

namespace task_scheduler
{
class MotionModel
{
public:
  /// holds may be null (node zones as points: a vehicle leaves a node as soon as it moves). motion: how the
  /// vehicles move (the lane graph's, LaneGraph::motion).
  /// @throws std::invalid_argument if motion is invalid
  MotionModel(const ResourceModel& model, const ArcHolds* holds, const map_processing::VehicleMotion& motion);

  const map_processing::VehicleMotion& params() const { return params_; }
  const ResourceModel& model() const { return *model_; }

  /// Seconds to turn in place from one heading to another (0 below the threshold).
  double turn(double from, double to) const;
  /// Heading of the first and of the last segment of arc driven from node `from`.
  double startHeading(map_processing::ArcId arc, map_processing::NodeId from) const;
  double endHeading(map_processing::ArcId arc, map_processing::NodeId from) const;
  /// Seconds to drive arc from `from` to its other end, with the turns at its inner vertices.
  double driveTime(map_processing::ArcId arc, map_processing::NodeId from) const;
  /// Distance before `end` on arc at which a vehicle waits for the node (the hold point); 0 without holds.
  double hold(map_processing::ArcId arc, map_processing::NodeId end) const;

  /// The timing of each stage of a route (routeGeometry of its path): stage i's dwell runs from its grant to the
  /// request of stage i + 1 when nobody is in the way (with dwell_at[node] added at the nodes where the vehicle
  /// stops to work), its clear from that grant to the release of stage i. start_heading: the vehicle's heading at
  /// the route's first node.
  std::vector<VisitTiming> stageTimings(const std::vector<StageGeometry>& stages, double start_heading,
                                        const std::map<map_processing::NodeId, double>& dwell_at) const;

private:
  struct ArcDrive
  {
    double start_heading = 0.0, end_heading = 0.0, time = 0.0;
  };
  const ArcDrive& drive(map_processing::ArcId arc, map_processing::NodeId from) const;

  const ResourceModel* model_;
  const ArcHolds* holds_;
  map_processing::VehicleMotion params_;
  std::vector<ArcDrive> forward_, backward_;  ///< per arc
};

/// Heading of the segment a -> b.
double headingOf(map_processing::Point2 a, map_processing::Point2 b);

}  // namespace task_scheduler
