#include "agv_controller/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agv_controller
{
namespace
{
/// Points closer than this are merged: they carry no direction.
constexpr double kMinSegment = 1e-3;
/// A leg end counts as reached this close (m along the path); the approach creeps, so it is exact.
constexpr double kReached = 0.002;
/// Bends sharper than this (rad) are turned on bend_radius at their corner; gentler ones (a curve's samples)
/// swing the footprint out by less than 0.03 m with the full look-ahead.
constexpr double kTightBend = 0.15;

double headingOf(const Point2& a, const Point2& b)
{
  return std::atan2(b.y - a.y, b.x - a.x);
}

double clampAbs(double value, double limit)
{
  return std::max(-limit, std::min(limit, value));
}

}  // namespace

PathFollower::PathFollower(const ControllerParams& params) : params_(params) {}

std::string PathFollower::setPath(const std::vector<Point2>& points, double final_yaw, bool precise, const Pose2& pose)
{
  if (points.empty())
    return "path: no points";
  for (const Point2& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return "path: a point is not finite";
  if (std::isinf(final_yaw))
    return "final_yaw: must be finite or NaN";

  std::vector<Point2> kept;
  // A single point (or one where the vehicle stands) is a path from the vehicle to it.
  if (points.size() == 1)
    kept.push_back({pose.x, pose.y});
  for (const Point2& p : points)
    if (kept.empty() || std::hypot(p.x - kept.back().x, p.y - kept.back().y) > kMinSegment)
      kept.push_back(p);
  if (kept.size() == 1)
    kept.push_back(kept.front());  // zero length: only the stop checks and the heading remain

  points_ = std::move(kept);
  final_yaw_ = final_yaw;
  precise_ = precise;
  s_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    s_[i] = s_[i - 1] + std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y);

  // Curvature at each inner point: its turn over the shorter of its segments, or over the look-ahead
  // (pure pursuit cuts a corner on about that length).
  v_limit_.assign(points_.size(), params_.max_speed);
  bends_.clear();
  legs_.clear();
  for (std::size_t i = 1; i + 1 < points_.size(); ++i)
  {
    const double turn =
      std::abs(wrapAngle(headingOf(points_[i], points_[i + 1]) - headingOf(points_[i - 1], points_[i])));
    if (turn > params_.turn_in_place_angle)
    {
      legs_.push_back(i);
      bends_.push_back(s_[i]);  // the rest of the turn, after the turn in place, is driven on bend_radius too
      v_limit_[i] = 0.0;
      continue;
    }
    const double span = std::min({s_[i] - s_[i - 1], s_[i + 1] - s_[i], params_.lookahead});
    const double curvature = turn / std::max(span, kMinSegment);
    if (curvature > 1e-9)
      v_limit_[i] = std::min(params_.max_speed, std::sqrt(params_.max_lateral_accel / curvature));
    if (turn > kTightBend)
    {
      bends_.push_back(s_[i]);
      v_limit_[i] = std::min(v_limit_[i], params_.max_yaw_rate * params_.bend_radius);
    }
  }
  legs_.push_back(points_.size() - 1);
  v_limit_.back() = 0.0;

  state_ = FollowState::Following;
  phase_ = Phase::Drive;
  failure_.clear();
  leg_ = 0;
  segment_ = 0;
  s_proj_ = 0.0;
  turning_ = false;
  attempts_ = 0;
  sq_sum_ = 0.0;
  sq_count_ = 0;
  project({pose.x, pose.y});
  return "";
}

void PathFollower::cancel()
{
  if (state_ == FollowState::Following)
    state_ = FollowState::Idle;
}

void PathFollower::abort(const std::string& failure)
{
  if (state_ != FollowState::Following)
    return;
  state_ = FollowState::Failed;
  failure_ = failure;
}

double PathFollower::progress() const
{
  if (s_.empty())
    return 0.0;
  if (state_ == FollowState::Done)
    return length();
  return std::max(0.0, std::min(s_proj_, length()));
}

double PathFollower::crossTrackRms() const
{
  return sq_count_ == 0 ? 0.0 : std::sqrt(sq_sum_ / static_cast<double>(sq_count_));
}

void PathFollower::project(const Point2& p)
{
  const std::size_t leg_end = legs_[leg_];
  const double window_end = s_proj_ + 2.0 * params_.lookahead + 0.5;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = segment_; i < leg_end && s_[i] <= window_end; ++i)
  {
    const Point2& a = points_[i];
    const Point2& b = points_[i + 1];
    const double len = s_[i + 1] - s_[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    double t = len > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / (len * len) : 0.0;
    // Beyond the leg's end (and before the path's start) the projection runs on along the line, so
    // an overshoot reads as negative remaining distance.
    const double t_min = i == 0 ? -std::numeric_limits<double>::infinity() : 0.0;
    const double t_max = i + 1 == leg_end ? std::numeric_limits<double>::infinity() : 1.0;
    t = std::max(t_min, std::min(t_max, t));
    const double qx = a.x + t * dx, qy = a.y + t * dy;
    const double d = std::hypot(p.x - qx, p.y - qy);
    const double s = s_[i] + t * len;
    if (d < best - 1e-9 && s >= s_proj_ - 0.05)
    {
      best = d;
      segment_ = i;
      s_proj_ = s;
      lateral_ = d;
    }
  }
}

double PathFollower::profileSpeed(double s) const
{
  const double a = params_.max_accel;
  double v = params_.max_speed;
  for (std::size_t i = segment_; i <= legs_[leg_]; ++i)
  {
    const double ahead = s_[i] - s;
    if (ahead < -params_.lookahead)
      continue;
    v = std::min(v, std::sqrt(v_limit_[i] * v_limit_[i] + 2.0 * a * std::max(0.0, ahead)));
  }
  return v;
}

VelocityCommand PathFollower::turn(double err, double dt) const
{
  if (std::abs(last_.v) > 1e-6)  // brake first
  {
    const double dv = params_.max_accel * dt;
    return {std::abs(last_.v) <= dv ? 0.0 : last_.v - std::copysign(dv, last_.v), 0.0};
  }
  // Decelerating to stop exactly at the heading; never overshooting within one step.
  double w =
    std::min({params_.max_yaw_rate, std::sqrt(2.0 * params_.max_yaw_accel * std::abs(err)), std::abs(err) / dt});
  w = std::max(w, std::min(params_.min_yaw_rate, std::abs(err) / dt));
  w = std::copysign(w, err);
  // Yaw acceleration limit from the last command.
  const double dw = params_.max_yaw_accel * dt;
  w = std::max(last_.w - dw, std::min(last_.w + dw, w));
  return {0.0, w};
}

VelocityCommand PathFollower::stopWith(FollowState state, const std::string& failure)
{
  state_ = state;
  failure_ = failure;
  last_ = {};
  return last_;
}

VelocityCommand PathFollower::update(const Pose2& pose, double dt)
{
  if (!(dt > 0.0))
    return last_;
  // Idle, done, failed or held: brake to a stop within the acceleration limits.
  if (state_ != FollowState::Following || held_)
    return brake(dt);
  switch (phase_)
  {
    case Phase::Drive:
      last_ = drive(pose, dt);
      break;
    case Phase::Reposition:
      last_ = reposition(pose, dt);
      break;
    case Phase::Align:
      last_ = align(pose, dt);
      break;
  }
  if (state_ != FollowState::Following)
    last_ = {};
  return last_;
}

VelocityCommand PathFollower::brake(double dt)
{
  const double dv = params_.max_accel * dt, dw = params_.max_yaw_accel * dt;
  last_.v = std::abs(last_.v) <= dv ? 0.0 : last_.v - std::copysign(dv, last_.v);
  last_.w = std::abs(last_.w) <= dw ? 0.0 : last_.w - std::copysign(dw, last_.w);
  return last_;
}

VelocityCommand PathFollower::drive(const Pose2& pose, double dt)
{
  project({pose.x, pose.y});
  const std::size_t leg_end = legs_[leg_];
  const double remaining = s_[leg_end] - s_proj_;
  if (remaining <= kReached)
  {
    if (leg_ + 1 < legs_.size())
    {
      // A sharp corner: on to the next leg, which starts with a turn in place (down to half of
      // turn_in_place_angle, however sharp the corner: the rest of a corner driven as a curve swings the
      // footprint out of the floor the scheduler reserves for turning in place at the corner).
      segment_ = leg_end;
      ++leg_;
      turning_ = true;
      s_proj_ = s_[leg_end];
      project({pose.x, pose.y});
      return {0.0, 0.0};
    }
    arrived(pose);
    return {0.0, 0.0};
  }

  // The look-ahead point, on the line beyond the leg's end once it gets there, so the steering stays
  // calm right up to the stop. Near a tight bend it comes down to bend_radius: the vehicle turns at the
  // corner instead of rounding it on the look-ahead, which swings the footprint 0.14 m out at a 0.5 rad
  // bend (the aisles' lane changes), out of the floor the scheduler reserves for turning at the corner.
  double lookahead = params_.lookahead;
  for (const double b : bends_)
    lookahead = std::min(lookahead, std::max(params_.bend_radius, std::abs(b - s_proj_)));
  const double s_target = s_proj_ + lookahead;
  Point2 target;
  if (s_target >= s_[leg_end])
  {
    const Point2& a = points_[leg_end - 1];
    const Point2& b = points_[leg_end];
    const double len = s_[leg_end] - s_[leg_end - 1];
    const double beyond = s_target - s_[leg_end];
    target = {b.x + (b.x - a.x) / len * beyond, b.y + (b.y - a.y) / len * beyond};
  }
  else
  {
    std::size_t i = segment_;
    while (i + 1 < leg_end && s_[i + 1] < s_target)
      ++i;
    const double len = s_[i + 1] - s_[i];
    const double t = len > 0.0 ? (s_target - s_[i]) / len : 0.0;
    target = {points_[i].x + t * (points_[i + 1].x - points_[i].x),
              points_[i].y + t * (points_[i + 1].y - points_[i].y)};
  }
  const Pose2 local = between(pose, {target.x, target.y, 0.0});
  const double alpha = std::atan2(local.y, local.x);
  if (std::abs(alpha) > params_.turn_in_place_angle ||
      (turning_ && std::abs(alpha) > 0.5 * params_.turn_in_place_angle))
  {
    turning_ = true;
    return turn(alpha, dt);
  }
  turning_ = false;
  sq_sum_ += lateral_ * lateral_;
  ++sq_count_;

  const double dist2 = local.x * local.x + local.y * local.y;
  const double curvature = dist2 > 1e-12 ? 2.0 * local.y / dist2 : 0.0;
  double v = profileSpeed(s_proj_);
  if (std::abs(curvature) > 1e-9)
    v = std::min(
      {v, std::sqrt(params_.max_lateral_accel / std::abs(curvature)), params_.max_yaw_rate / std::abs(curvature)});
  // Creep the last bit and never step beyond the end in one control period.
  v = std::max(v, params_.approach_speed);
  v = std::min(v, remaining / dt);
  v = std::min(v, last_.v + params_.max_accel * dt);
  v = std::max(v, 0.0);
  return {v, clampAbs(v * curvature, params_.max_yaw_rate)};
}

void PathFollower::arrived(const Pose2& pose)
{
  const Point2& end = points_.back();
  const double error = std::hypot(pose.x - end.x, pose.y - end.y);
  const double tolerance = precise_ ? params_.position_tolerance : params_.coarse_position_tolerance;
  if (error > tolerance)
  {
    if (attempts_ >= params_.max_reposition_attempts)
    {
      stopWith(FollowState::Failed, "station: stopped " + std::to_string(error) + " m from the end, tolerance " +
                                      std::to_string(tolerance) + " m");
      return;
    }
    ++attempts_;
    phase_ = Phase::Reposition;
    return;
  }
  if (std::isnan(final_yaw_))
  {
    stopWith(FollowState::Done);
    return;
  }
  phase_ = Phase::Align;
}

VelocityCommand PathFollower::reposition(const Pose2& pose, double dt)
{
  // Straight to the end point, forwards or backwards, whichever needs the smaller turn: turning in
  // place keeps the position, so driving straight after it is exact.
  const Point2& end = points_.back();
  const Pose2 local = between(pose, {end.x, end.y, 0.0});
  const double tolerance = precise_ ? params_.position_tolerance : params_.coarse_position_tolerance;
  const double close = 0.3 * tolerance;
  if (std::hypot(local.x, local.y) < close || (std::abs(local.x) < kReached && std::abs(local.y) <= close))
  {
    phase_ = Phase::Drive;
    arrived(pose);
    return {0.0, 0.0};
  }
  const bool backwards = local.x < 0.0;
  const double bearing = wrapAngle(std::atan2(local.y, local.x) + (backwards ? M_PI : 0.0));
  if (std::abs(local.y) > close)
    return turn(bearing, dt);
  const double v = std::max(
    0.0, std::min({params_.approach_speed, std::abs(local.x) / dt, std::abs(last_.v) + params_.max_accel * dt}));
  return {backwards ? -v : v, 0.0};
}

VelocityCommand PathFollower::align(const Pose2& pose, double dt)
{
  const double err = wrapAngle(final_yaw_ - pose.yaw);
  if (std::abs(err) < 0.5 * params_.heading_tolerance)
    return stopWith(FollowState::Done);
  return turn(err, dt);
}

}  // namespace agv_controller
