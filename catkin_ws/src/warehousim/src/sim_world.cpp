#include "warehousim/sim_world.h"

#include <warehouse_model/lift_rules.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "warehousim/vehicle_faults.h"

namespace warehousim
{
namespace
{
using map_processing::Point2;
constexpr double kAtStation = 0.05;  ///< m: how close to a station node a lift is accepted
/// Headings within 45 degrees count as the same way. With a margin: generated lanes bend by exactly 45 degrees,
/// and a vehicle beyond such a bend must still stop the one behind it (generated hall 12 collided there).
const double kAligned = std::cos(M_PI / 4) - 1e-3;
const double kFollowing = std::cos(M_PI / 3);
constexpr double kSweepMargin = 0.05;  ///< m kept beyond a turning neighbour's corners by the bumper

}  // namespace

SimWorld::SimWorld(const map_processing::LaneGraph& graph, const SimParams& params, std::size_t vehicles)
  : graph_(graph), params_(params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("warehousim: " + invalid);
  const std::vector<NodeId> docks = graph.stations(map_processing::NodeKind::Dock);
  if (vehicles > docks.size())
    throw std::invalid_argument("warehousim: " + std::to_string(vehicles) + " vehicles but only " +
                                std::to_string(docks.size()) + " docks");
  for (std::size_t v = 0; v < vehicles; ++v)
  {
    Vehicle vehicle;
    vehicle.dock = vehicle.last_node = docks[v];
    vehicle.passed = graph.node(docks[v]).position;
    vehicle.pose = map_processing::poseAt(vehicle.passed, 0.0);
    if (!graph.outArcs(docks[v]).empty())
    {
      const map_processing::ArcId arc = graph.outArcs(docks[v]).front();
      const Point2 ahead = graph.node(graph.otherEnd(arc, docks[v])).position - vehicle.pose.position();
      vehicle.pose.yaw = std::atan2(ahead.y, ahead.x);
    }
    vehicles_.push_back(vehicle);
  }
  for (const VehicleFault& fault : parseFaults(params.faults, vehicles))
  {
    Vehicle& vehicle = vehicles_[fault.vehicle];
    vehicle.speed_factor = std::min(vehicle.speed_factor, fault.speed_factor);
    if (fault.pause_s > 0.0)
      vehicle.pauses.emplace_back(fault.pause_at, fault.pause_at + fault.pause_s);
    if (fault.restart_s > 0.0)  // its process is down: it stands still (and gets no commands)
      vehicle.pauses.emplace_back(fault.restart_at, fault.restart_at + fault.restart_s);
    if (fault.break_at >= 0.0)  // broken down: stopped for ever
      vehicle.pauses.emplace_back(fault.break_at, std::numeric_limits<double>::infinity());
  }
  for (NodeId id : graph.stations(map_processing::NodeKind::Loading))
    loading_.push_back({id, 0.0, false});
}

void SimWorld::goTo(std::size_t v, PathCommand command)
{
  Vehicle& vehicle = vehicles_.at(v);
  if (command.path.empty())
    command.path.push_back(graph_.node(command.target).position);
  if (vehicle.rejoin && vehicle.queue.empty())
  {
    // On from the point of the path nearest to where it stands: to the end of that segment.
    vehicle.rejoin = false;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < command.path.size(); ++i)
    {
      const Point2 a = command.path[i], ab = command.path[i + 1] - a;
      const double length2 = ab.x * ab.x + ab.y * ab.y;
      const Point2 ap = vehicle.pose.position() - a;
      const double t = length2 > 0.0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / length2, 0.0, 1.0) : 0.0;
      const double d = map_processing::distance(vehicle.pose.position(), a + t * ab);
      if (d < best - 1e-9)
      {
        best = d;
        vehicle.next_point = i + 1;
        vehicle.passed = a;
      }
    }
  }
  vehicle.queue.push_back(std::move(command));
}

void SimWorld::restart(std::size_t v)
{
  Vehicle& vehicle = vehicles_.at(v);
  vehicle.queue.clear();
  vehicle.next_point = 0;
  vehicle.lift.active = false;
  vehicle.rejoin = true;
}

SimWorld::Station* SimWorld::stationAt(std::size_t v)
{
  for (Station& station : loading_)
    if (map_processing::distance(graph_.node(station.node).position, vehicles_[v].pose.position()) < kAtStation)
      return &station;
  return nullptr;
}

void SimWorld::lift(std::size_t v, bool up, std::uint64_t ref)
{
  Vehicle& vehicle = vehicles_.at(v);
  vehicle.lift = {true, up, ref, now_ + (up ? params_.lift_up_s : params_.lift_down_s)};
  if (up)
    if (Station* station = stationAt(v))
      vehicle.lift.done_at = std::max(vehicle.lift.done_at, station->available_at + params_.lift_up_s);
}

bool SimWorld::still(std::size_t v) const
{
  return vehicles_.at(v).queue.empty() && !vehicles_.at(v).lift.active;
}

Footprint SimWorld::footprint(std::size_t v) const
{
  const bool carrying = loaded(v);
  return {vehicles_.at(v).pose,
          carrying ? std::max(params_.vehicle_length, params_.load_length) : params_.vehicle_length,
          carrying ? std::max(params_.vehicle_width, params_.load_width) : params_.vehicle_width};
}

std::size_t SimWorld::blocker(std::size_t v, Point2 direction) const
{
  // Following traffic only: someone within a vehicle length plus the gap straight ahead, heading our way, or
  // turning in place there, or the one we stopped behind last, until it has left the space ahead; or one ahead
  // on our lane (on the segment we drive, or past its end: round a bend, its footprint still reaches across
  // ours while it drives off) that the gap's advance would touch. Crossing and head-on traffic is the
  // supervisor's to prevent; the monitor must see it. Waiting for a turn cannot deadlock: a turn in place waits
  // for nobody, and the one ahead drives away from us.
  //
  // Where we stop or turn away at the end of this segment, the gap is only the rest of the segment: the one
  // ahead is not in our way, and the supervisor, which granted the node, knows nothing of a bumper that would
  // hold us a few centimetres short of it, behind a vehicle it has let go on (generated hall 148: 5 vehicles
  // stuck for good). But never less than what keeps us out of the sweep of the one ahead turning in place, nor
  // it out of ours (generated hall 42 with a slow vehicle ahead: it turned into the follower).
  const Vehicle& vehicle = vehicles_[v];
  const Point2 p = vehicle.pose.position();
  const double heading = std::atan2(direction.y, direction.x);
  const Point2 goal = vehicle.queue.front().path[vehicle.next_point];
  const Footprint own = footprint(v);
  // The larger of vehicle and load: the one ahead may carry a load this one does not.
  const double length = std::max(params_.vehicle_length, params_.load_length);
  const double sweep =
    std::hypot(length, std::max(params_.vehicle_width, params_.load_width)) / 2.0 - length / 2.0 + kSweepMargin;
  const double look_ahead = continuesStraight(v)
                              ? params_.following_gap
                              : std::min(params_.following_gap, std::max(sweep, map_processing::distance(p, goal)));
  const Footprint advanced{map_processing::poseAt(p + look_ahead * direction, heading), own.length, own.width};
  // Whether q lies on the rest of our path, from where we are through the points still ahead (no copy of it:
  // this runs for every vehicle at every step).
  const map_processing::Polyline& path = vehicle.queue.front().path;
  const auto onRestOfPath = [&](Point2 q)
  {
    Point2 from = p;
    for (std::size_t i = vehicle.next_point; i < path.size(); from = path[i++])
      if (map_processing::distanceToSegment(q, from, path[i]) < 0.01)
        return true;
    return false;
  };
  // Each rule below needs the other's footprint within look_ahead of ours (the advanced one overlapping it, or it
  // ahead within the lengths plus look_ahead and across within the widths): whoever is farther is skipped before
  // any trigonometry, exactly as the rules would.
  const double within = look_ahead + reach(own) + 0.5 * (length + std::max(params_.vehicle_width, params_.load_width));
  for (std::size_t u = 0; u < vehicles_.size(); ++u)
  {
    if (u == v)
      continue;
    const Vehicle& other = vehicles_[u];
    const Point2 apart = other.pose.position() - p;
    if (map_processing::dot(apart, apart) >= within * within)
      continue;
    const double alignment = std::cos(other.pose.yaw - heading);
    const bool on_our_lane = map_processing::distance(other.passed, goal) < 1e-3 ||
                             (!other.queue.empty() && other.next_point < other.queue.front().path.size() &&
                              map_processing::distance(other.queue.front().path[other.next_point], goal) < 1e-3);
    if (on_our_lane && alignment > -std::cos(M_PI / 4) && overlap(advanced, footprint(u)))
      return u;
    // Ahead on the rest of our path, having passed one of its points (a bend, a junction) that our path's points
    // do not name exactly (each command's path is its own: a hold point, a slice): generated hall 60, a slow
    // vehicle beyond a 46-degree bend, which the rules above missed. Heading within 60 degrees of our way: one
    // crossing our path is the supervisor's to keep apart, and the monitor's to see.
    if (alignment >= kFollowing && overlap(advanced, footprint(u)) &&
        map_processing::distance(other.passed, p) > 1e-3 && onRestOfPath(other.passed))
      return u;
    const double ahead = map_processing::dot(apart, direction);
    const Footprint theirs = footprint(u);
    if (ahead <= 1e-6 || ahead >= 0.5 * (own.length + theirs.length) + look_ahead ||
        std::fabs(map_processing::cross(direction, apart)) >= 0.5 * (own.width + theirs.width))
      continue;
    if (alignment >= kAligned || other.turning || (vehicle.following == u && alignment > -std::cos(M_PI / 4)))
      return u;
  }
  return SIZE_MAX;
}

bool SimWorld::continuesStraight(std::size_t v) const
{
  const Vehicle& vehicle = vehicles_[v];
  const Point2 from = vehicle.pose.position();
  const Point2 goal = vehicle.queue.front().path[vehicle.next_point];
  // The first point after the goal that is not the goal itself, in this path or the next one queued.
  for (std::size_t c = 0; c < vehicle.queue.size(); ++c)
  {
    const map_processing::Polyline& path = vehicle.queue[c].path;
    for (std::size_t i = c == 0 ? vehicle.next_point + 1 : 0; i < path.size(); ++i)
      if (map_processing::distance(path[i], goal) > 1e-6)
        return map_processing::dot(goal - from, path[i] - goal) >
               std::cos(M_PI / 4) * map_processing::norm(goal - from) * map_processing::norm(path[i] - goal);
  }
  return false;  // it stops at the goal
}

void SimWorld::finishLift(std::size_t v, std::vector<SimEvent>& events)
{
  Vehicle& vehicle = vehicles_[v];
  SimEvent event;
  event.kind = SimEvent::Kind::Lifted;
  event.vehicle = v;
  event.node = vehicle.last_node;
  event.ref = vehicle.lift.ref;
  event.up = vehicle.lift.up;
  event.time = now_;
  vehicle.lift.active = false;
  const map_processing::LaneNode& here = graph_.node(vehicle.last_node);
  const bool at_node = map_processing::distance(here.position, vehicle.pose.position()) < kAtStation;
  Station* station = event.up ? stationAt(v) : nullptr;
  const bool at_truck = at_node && here.kind == map_processing::NodeKind::Unloading;
  event.reason = warehouse_model::liftRefusal(event.up, vehicle.pallet >= 0, event.up ? station != nullptr : at_truck);
  event.ok = event.reason.empty();
  if (event.ok && event.up)
  {
    vehicle.pallet = next_pallet_++;
    vehicle.pallet_type = graph_.node(station->node).pallet_type;
    station->available_at = now_ + params_.production_delay_s;
  }
  else if (event.ok)
  {
    // At the end of the step, when the lift's report goes out: Time is the instant the system learns it.
    deliveries_.push_back({here.name, vehicle.pallet_type, vehicle.pallet, v, now_ + params_.step_s});
  }
  event.pallet = vehicle.pallet;
  event.pallet_type = vehicle.pallet_type;
  if (!event.up && event.ok)
  {
    vehicle.pallet = -1;
    vehicle.pallet_type.clear();
  }
  last_activity_ = now_;
  events.push_back(event);
}

double SimWorld::brakingLimit(std::size_t v, double speed) const
{
  const Vehicle& vehicle = vehicles_[v];
  const double a = params_.accel;
  const double horizon = speed * speed / (2.0 * a) + 1.0;  // nothing farther can slow it now
  double limit = speed, ahead = 0.0;
  Point2 at = vehicle.pose.position(), along{0.0, 0.0};
  bool first = true;
  // The speed from which it can still come down to end_speed within ahead, keeping it for one more step first.
  const double lag = a * params_.step_s;
  const auto brakeFor = [&](double end_speed)
  { limit = std::min(limit, -lag + std::sqrt(lag * lag + end_speed * end_speed + 2.0 * a * ahead)); };
  for (std::size_t c = 0; c < vehicle.queue.size(); ++c)
  {
    const map_processing::Polyline& path = vehicle.queue[c].path;
    for (std::size_t i = c == 0 ? vehicle.next_point : 0; i < path.size(); ++i)
    {
      const double length = map_processing::distance(at, path[i]);
      if (length < 1e-9)
        continue;
      const Point2 direction = (1.0 / length) * (path[i] - at);
      if (!first)
      {
        const double bend = std::acos(std::clamp(map_processing::dot(along, direction), -1.0, 1.0));
        if (bend > params_.turn_threshold)
        {
          brakeFor(0.0);
          return limit;
        }
        if (params_.bend_speed > 0.0 && bend > params_.bend_angle)
          brakeFor(params_.bend_speed);
      }
      first = false;
      ahead += length;
      if (ahead > horizon)
        return limit;
      at = path[i];
      along = direction;
    }
  }
  brakeFor(0.0);  // the end of what it has been sent
  return limit;
}

void SimWorld::move(std::size_t v, std::vector<SimEvent>& events)
{
  Vehicle& vehicle = vehicles_[v];
  double budget = params_.step_s;  // seconds of motion left in this step
  const double top_speed = params_.speed * vehicle.speed_factor, top_yaw_rate = params_.yaw_rate * vehicle.speed_factor;
  // The speed and turn rate of this step: the top ones in the paper's model; with accel (yaw_accel) what it has
  // reached, braking for what lies ahead, never below the approach speed that brings it in.
  double speed = top_speed, yaw_rate = top_yaw_rate, pace = top_speed;  // pace: the step's mean speed
  if (params_.accel > 0.0 && !vehicle.queue.empty())
  {
    const double least = params_.approach_speed * vehicle.speed_factor;
    speed =
      std::clamp(std::min(brakingLimit(v, top_speed), vehicle.v + params_.accel * params_.step_s), least, top_speed);
    pace = speed > vehicle.v ? 0.5 * (vehicle.v + speed) : speed;
  }
  bool drove = false, turned = false, mid_turn = false;
  vehicle.turning = false;
  while (budget > 1e-12 && !vehicle.queue.empty())
  {
    PathCommand& command = vehicle.queue.front();
    if (vehicle.next_point >= command.path.size())
    {
      vehicle.last_node = command.target;
      events.push_back({SimEvent::Kind::Arrived, v, command.target, command.ref, false, true, "", "", -1, now_});
      vehicle.queue.erase(vehicle.queue.begin());
      vehicle.next_point = 0;
      continue;
    }
    const Point2 goal = command.path[vehicle.next_point];
    const Point2 to_goal = goal - vehicle.pose.position();
    const double gap = map_processing::norm(to_goal);
    if (gap < 1e-9)
    {
      vehicle.passed = goal;
      ++vehicle.next_point;
      continue;
    }
    const double heading = std::atan2(to_goal.y, to_goal.x);
    const double error = map_processing::wrapAngle(heading - vehicle.pose.yaw);
    if (std::fabs(error) > params_.turn_threshold)
    {
      if (params_.accel > 0.0 && drove)
        break;  // it braked for this turn: it turns from a standstill, next step
      if (params_.yaw_accel > 0.0 && !turned)
      {
        const double least = top_yaw_rate * params_.approach_speed / params_.speed;
        yaw_rate = std::clamp(std::min(std::sqrt(2.0 * params_.yaw_accel * std::fabs(error)),
                                       vehicle.w + params_.yaw_accel * params_.step_s),
                              least, top_yaw_rate);
      }
      const double turn = std::min(std::fabs(error), yaw_rate * budget);
      vehicle.pose.yaw = map_processing::wrapAngle(vehicle.pose.yaw + std::copysign(turn, error));
      vehicle.turning = turned = true;
      mid_turn = turn < std::fabs(error);
      budget -= turn / yaw_rate;
      last_activity_ = now_;
      continue;
    }
    if (turned && params_.accel > 0.0)
      break;  // it drives off from a standstill, next step
    const Point2 direction = (1.0 / gap) * to_goal;
    vehicle.following = blocker(v, direction);
    if (vehicle.following != SIZE_MAX)
    {
      vehicle.v = vehicle.w = 0.0;
      return;
    }
    const double advance = std::min(gap, pace * budget);
    vehicle.pose = map_processing::poseAt(vehicle.pose.position() + advance * direction, heading);
    vehicle.distance += advance;
    budget -= advance / pace;
    drove = true;
    last_activity_ = now_;
    if (advance >= gap - 1e-12)
    {
      vehicle.pose = map_processing::poseAt(goal, vehicle.pose.yaw);
      vehicle.passed = goal;
      ++vehicle.next_point;
    }
  }
  vehicle.v = drove && !turned && !vehicle.queue.empty() ? speed : 0.0;  // at the end of its paths it stopped
  vehicle.w = mid_turn ? yaw_rate : 0.0;
}

std::vector<SimEvent> SimWorld::step()
{
  std::vector<SimEvent> events;
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    if (paused(v))
    {
      vehicles_[v].turning = false;
      vehicles_[v].v = vehicles_[v].w = 0.0;
      if (vehicles_[v].lift.active)
        vehicles_[v].lift.done_at += params_.step_s;  // the lift stops too
      continue;
    }
    if (vehicles_[v].lift.active)
    {
      if (now_ + params_.step_s >= vehicles_[v].lift.done_at - 1e-9)
        finishLift(v, events);
      continue;
    }
    move(v, events);
  }
  now_ns_ += std::llround(params_.step_s * 1e9);
  now_ = static_cast<double>(now_ns_ / 1000000000) + 1e-9 * static_cast<double>(now_ns_ % 1000000000);
  return events;
}

bool SimWorld::paused(std::size_t v) const
{
  for (const auto& [from, until] : vehicles_[v].pauses)
    if (now_ >= from - 1e-9 && now_ < until - 1e-9)
      return true;
  return false;
}

std::vector<std::string> SimWorld::describe() const
{
  std::vector<std::string> lines;
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    const Vehicle& vehicle = vehicles_[v];
    char pose[96];
    std::snprintf(pose, sizeof pose, " at (%.2f, %.2f) yaw %.2f", vehicle.pose.x, vehicle.pose.y, vehicle.pose.yaw);
    std::string line = vehicleName(v) + pose + ", " + std::to_string(vehicle.queue.size()) + " paths queued";
    if (vehicle.following != SIZE_MAX)
      line += ", stopped behind " + vehicleName(vehicle.following);
    lines.push_back(line);
  }
  return lines;
}

std::optional<std::size_t> SimWorld::vehicleIndex(const std::string& name) const
{
  return map_processing::vehicleIndex(name, vehicleCount());
}

}  // namespace warehousim
