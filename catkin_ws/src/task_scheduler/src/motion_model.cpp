#include "task_scheduler/motion_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace task_scheduler
{
using map_processing::ArcId;
using map_processing::NodeId;
using map_processing::Point2;
using map_processing::Polyline;

double headingOf(Point2 a, Point2 b)
{
  return std::atan2(b.y - a.y, b.x - a.x);
}

namespace
{
/// Drives a polyline from heading: seconds, heading updated to the last segment's.
double drivePolyline(const Polyline& points, double& heading, const MotionModel& motion)
{
  double time = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
  {
    const double length = map_processing::distance(points[k - 1], points[k]);
    if (length < 1e-9)
      continue;
    const double next = headingOf(points[k - 1], points[k]);
    time += motion.turn(heading, next) + length / motion.params().speed;
    heading = next;
  }
  return time;
}

}  // namespace

MotionModel::MotionModel(const ResourceModel& model, const ArcHolds* holds, const map_processing::VehicleMotion& params)
  : model_(&model), holds_(holds), params_(params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("MotionModel: " + invalid);
  const map_processing::LaneGraph& graph = model.graph();
  forward_.resize(graph.arcs().size());
  backward_.resize(graph.arcs().size());
  for (const map_processing::LaneArc& arc : graph.arcs())
    for (const bool reverse : {false, true})
    {
      Polyline points = arc.points;
      if (points.size() < 2)
        points = {graph.node(arc.from).position, graph.node(arc.to).position};
      if (reverse)
        std::reverse(points.begin(), points.end());
      ArcDrive& d = reverse ? backward_[arc.id] : forward_[arc.id];
      d.start_heading = d.end_heading = headingOf(points[0], points[1]);
      for (std::size_t k = 1; k < points.size(); ++k)
        if (map_processing::distance(points[k - 1], points[k]) > 1e-9)
        {
          d.start_heading = headingOf(points[k - 1], points[k]);
          break;
        }
      double heading = d.start_heading;
      d.time = drivePolyline(points, heading, *this);
      d.end_heading = heading;
    }
}

double MotionModel::turn(double from, double to) const
{
  const double angle = std::fabs(map_processing::wrapAngle(to - from));
  return angle > params_.turn_threshold ? angle / params_.yaw_rate : 0.0;
}

const MotionModel::ArcDrive& MotionModel::drive(ArcId arc, NodeId from) const
{
  return model_->graph().arc(arc).from == from ? forward_.at(arc) : backward_.at(arc);
}

double MotionModel::startHeading(ArcId arc, NodeId from) const
{
  return drive(arc, from).start_heading;
}

double MotionModel::endHeading(ArcId arc, NodeId from) const
{
  return drive(arc, from).end_heading;
}

double MotionModel::driveTime(ArcId arc, NodeId from) const
{
  return drive(arc, from).time;
}

double MotionModel::hold(ArcId arc, NodeId end) const
{
  if (holds_ == nullptr || !model_->isArc(model_->arcResource(arc)))
    return 0.0;
  return std::min(holds_->hold(arc, end), model_->graph().arc(arc).length);
}

std::vector<VisitTiming> MotionModel::stageTimings(const std::vector<StageGeometry>& stages, double start_heading,
                                                   const std::map<NodeId, double>& dwell_at) const
{
  // Walk the route at nominal speed, noting each stage's grant (where the vehicle asks for it, if nobody is in
  // the way) and release (where its body has left it).
  const std::size_t n = stages.size();
  std::vector<double> grant(n, 0.0), release(n, 0.0);
  double heading = start_heading;
  double t = 0.0;  // the vehicle's time along the route, no waiting
  const double speed = params_.speed;
  for (std::size_t i = 0; i < n; ++i)
  {
    const StageGeometry& stage = stages[i];
    if (model_->isArc(stage.stage.resource))
    {
      const ArcId arc = model_->resource(stage.stage.resource).arc;
      const ArcDrive& d = drive(arc, stage.entry);
      grant[i] = t;  // asked for at its entry node, before turning into it
      const double turning = turn(heading, d.start_heading);
      if (i > 0)
        release[i - 1] = t + turning + hold(arc, stage.entry) / speed;
      const double to_hold = std::max(0.0, d.time - hold(arc, stage.exit) / speed);
      t += turning + to_hold;  // at the hold point: asks for the next node
      heading = d.end_heading;
      continue;
    }
    // A node or cluster: granted at the hold point before it (or where the route starts).
    grant[i] = t;
    if (i > 0 && model_->isArc(stages[i - 1].stage.resource))
    {
      const ArcId arc = model_->resource(stages[i - 1].stage.resource).arc;
      t += hold(arc, stage.entry) / speed;
      release[i - 1] = t;
    }
    else if (i > 0)
    {
      // Straight from a node into a cluster: the previous node is left after a vehicle length's drive.
      release[i - 1] = t + std::min(stage.length, model_->mergeDistance()) / speed;
    }
    // Through the cluster's nodes, working where the route works; it is left as the next stage says.
    for (std::size_t node = 0; node < stage.nodes.size(); ++node)
    {
      const Polyline piece = slice(stage.points, node == 0 ? 0.0 : stage.node_s[node - 1], stage.node_s[node]);
      t += drivePolyline(piece, heading, *this);
      const auto dwell = dwell_at.find(stage.nodes[node]);
      if (dwell != dwell_at.end())
        t += dwell->second;
    }
  }
  std::vector<VisitTiming> out(n);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    out[i].dwell = std::max(0.0, grant[i + 1] - grant[i]);
    out[i].clear = std::max(0.0, release[i] - grant[i + 1]);
  }
  return out;
}

}  // namespace task_scheduler
