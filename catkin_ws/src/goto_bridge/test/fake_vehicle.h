#pragma once
/// A vehicle for the bridge tests: it drives along the latest path at a constant speed (wall time),
/// lifts in a fixed time, and fails where told to.
#include <cmath>
#include <string>
#include <vector>

#include "goto_bridge/vehicle_interface.h"

namespace goto_bridge
{
class FakeVehicle : public VehicleInterface
{
public:
  struct PathCall
  {
    std::vector<goto_protocol::GotoPoint> points;
    double final_yaw = 0.0;
    bool precise = false;
    double time = 0.0;
  };

  bool is_ready = true;      ///< ready() answers this
  double speed = 2.0;        ///< m/s
  double lift_time = 0.1;    ///< s
  std::string fail_lift;     ///< non-empty: the next lift fails with this reason
  double fail_path_at = -1;  ///< >= 0: the path fails this far along it (m), with fail_reason
  std::string fail_reason = "obstacle: blocked for good";

  std::vector<PathCall> paths;  ///< every followPath call
  std::vector<bool> lifts;      ///< every lift call
  int stops = 0;                ///< paths driven to their end (the vehicle stood still there)
  int stop_calls = 0;           ///< stopPath calls
  double driven = 0.0;          ///< total distance, m

  /// Advances to time now.
  void advance(double now)
  {
    const double dt = last_ < 0.0 ? 0.0 : now - last_;
    last_ = now;
    now_ = now;
    if (path_state_ == RequestState::Active)
    {
      const double step = std::min(speed * dt, length_ - progress_);
      progress_ += step;
      driven += step;
      if (fail_path_at >= 0.0 && progress_ >= fail_path_at)
      {
        fail_path_at = -1.0;
        path_state_ = RequestState::Failed;
      }
      else if (progress_ >= length_ - 1e-9)
      {
        path_state_ = RequestState::Succeeded;
        ++stops;
      }
    }
    if (lift_state_ == RequestState::Active && now >= lift_done_)
    {
      lift_state_ = fail_lift.empty() ? RequestState::Succeeded : RequestState::Failed;
      lift_failure_ = fail_lift;
      fail_lift.clear();
    }
  }

  bool ready() const override { return is_ready; }

  void followPath(const std::vector<goto_protocol::GotoPoint>& points, double final_yaw, bool precise) override
  {
    paths.push_back({points, final_yaw, precise, now_});
    path_ = points;
    length_ = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
      length_ += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
    progress_ = 0.0;
    path_state_ = RequestState::Active;
  }
  void stopPath() override
  {
    ++stop_calls;
    path_state_ = RequestState::Idle;
  }
  RequestState pathState() const override { return path_state_; }
  double pathProgress() const override { return progress_; }
  std::string pathFailure() const override { return fail_reason; }

  void lift(bool up) override
  {
    lifts.push_back(up);
    lift_state_ = RequestState::Active;
    lift_done_ = now_ + lift_time;
  }
  RequestState liftState() const override { return lift_state_; }
  std::string liftFailure() const override { return lift_failure_; }

  bool pose(goto_protocol::PoseReport& pose) const override
  {
    const goto_protocol::GotoPoint p = here();
    pose.x = p.x;
    pose.y = p.y;
    pose.yaw = 0.0;
    return true;
  }

  /// Where along the latest path the vehicle is.
  goto_protocol::GotoPoint here() const
  {
    if (path_.empty())
      return {0.0, 0.0};
    double left = progress_;
    for (std::size_t i = 1; i < path_.size(); ++i)
    {
      const double len = std::hypot(path_[i].x - path_[i - 1].x, path_[i].y - path_[i - 1].y);
      if (left <= len && len > 0.0)
        return {path_[i - 1].x + (path_[i].x - path_[i - 1].x) * left / len,
                path_[i - 1].y + (path_[i].y - path_[i - 1].y) * left / len};
      left -= len;
    }
    return path_.back();
  }
  bool moving() const { return path_state_ == RequestState::Active; }

private:
  std::vector<goto_protocol::GotoPoint> path_;
  double length_ = 0.0;
  double progress_ = 0.0;
  RequestState path_state_ = RequestState::Idle;
  RequestState lift_state_ = RequestState::Idle;
  std::string lift_failure_;
  double lift_done_ = 0.0;
  double last_ = -1.0;
  double now_ = 0.0;
};

}  // namespace goto_bridge
