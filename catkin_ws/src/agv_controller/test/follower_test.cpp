#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <limits>

#include "agv_controller/controller.h"
#include "kinematic_model.h"

namespace agv_controller
{
namespace
{
/// Distance from p to the polyline, and the arc length of the nearest point.
double distanceToPath(const std::vector<Point2>& path, const Pose2& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((p.x - path[i].x) * dx + (p.y - path[i].y) * dy) / len2 : 0.0;
    t = std::max(0.0, std::min(1.0, t));
    best = std::min(best, std::hypot(p.x - path[i].x - t * dx, p.y - path[i].y - t * dy));
  }
  return best;
}

std::vector<Point2> arc(Point2 centre, double radius, double from, double to, int samples)
{
  std::vector<Point2> points;
  for (int i = 0; i <= samples; ++i)
  {
    const double a = from + (to - from) * i / samples;
    points.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return points;
}

struct RunResult
{
  FollowState state = FollowState::Idle;
  std::string failure;
  double rms = 0.0;  ///< true cross-track error while moving, m
  double max = 0.0;
  double stop_error = 0.0;     ///< true distance from the last point at the end, m
  double heading_error = 0.0;  ///< true, rad
  double duration = 0.0;       ///< s
  double max_speed = 0.0;
  double max_yaw_rate = 0.0;
  double max_accel = 0.0;
  double min_speed_after_start = std::numeric_limits<double>::infinity();
  double overshoot = 0.0;  ///< how far beyond the end along the last segment, m
};

/// Follows path with the controller (EKF in the loop) on the kinematic model: odometry 50 Hz, fixes
/// 5 Hz, control 25 Hz.
/// observe, if given, sees the true pose after every step.
RunResult run(const std::vector<Point2>& path, double final_yaw, bool precise, unsigned seed, const Pose2& start,
              const ControllerParams& params = ControllerParams(), double limit_s = 120.0,
              const std::function<void(const Pose2&)>& observe = {})
{
  KinematicModel model(seed, start);
  Controller controller(params);
  const double dt = 0.02;
  double t = 0.0;
  controller.odometry(t, model.odom);
  controller.poseFix(t, model.fix(), model.fixCovariance());
  EXPECT_EQ(controller.followPath(t, path, final_yaw, precise), "");
  RunResult r;
  double sq = 0.0;
  int count = 0;
  VelocityCommand cmd, previous;
  for (int i = 1; t < limit_s; ++i)
  {
    t = i * dt;
    model.step(cmd, dt);
    if (observe)
      observe(model.truth);
    controller.odometry(t, model.odom);
    if (i % 10 == 0)
      controller.poseFix(t, model.fix(), model.fixCovariance());
    if (i % 2 == 0)
    {
      previous = cmd;
      cmd = controller.update(t, 2 * dt);
      r.max_speed = std::max(r.max_speed, std::abs(cmd.v));
      r.max_yaw_rate = std::max(r.max_yaw_rate, std::abs(cmd.w));
      if (cmd.v > previous.v)
        r.max_accel = std::max(r.max_accel, (cmd.v - previous.v) / (2 * dt));
      if (controller.state() != FollowState::Following)
        break;
    }
    if (std::abs(cmd.v) > 1e-6)
    {
      const double d = distanceToPath(path, model.truth);
      sq += d * d;
      ++count;
      r.max = std::max(r.max, d);
    }
  }
  r.state = controller.state();
  r.failure = controller.failure();
  r.rms = count > 0 ? std::sqrt(sq / count) : 0.0;
  r.stop_error = std::hypot(model.truth.x - path.back().x, model.truth.y - path.back().y);
  r.heading_error = std::isnan(final_yaw) ? 0.0 : std::abs(wrapAngle(model.truth.yaw - final_yaw));
  r.duration = t;
  if (path.size() >= 2)
  {
    const Point2& a = path[path.size() - 2];
    const Point2& b = path.back();
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    r.overshoot = ((model.truth.x - b.x) * (b.x - a.x) + (model.truth.y - b.y) * (b.y - a.y)) / len;
  }
  return r;
}

void report(const std::string& name, const std::vector<RunResult>& runs)
{
  double rms = 0.0, max = 0.0, stop = 0.0, heading = 0.0;
  for (const RunResult& r : runs)
  {
    rms = std::max(rms, r.rms);
    max = std::max(max, r.max);
    stop = std::max(stop, r.stop_error);
    heading = std::max(heading, r.heading_error);
  }
  std::cout << "[ figures  ] " << name << " over " << runs.size() << " seeds: cross-track RMS <= " << rms << " m, max "
            << max << " m; stop error <= " << stop << " m, heading error <= " << heading << " rad\n";
}

std::vector<RunResult> runSeeds(const std::vector<Point2>& path, double final_yaw, bool precise, const Pose2& start)
{
  std::vector<RunResult> runs;
  for (unsigned seed = 1; seed <= 8; ++seed)
    runs.push_back(run(path, final_yaw, precise, seed, start));
  return runs;
}

TEST(FollowerTest, TracksAStraightPath)
{
  const std::vector<Point2> path{{0.0, 0.0}, {8.0, 0.0}};
  const auto runs = runSeeds(path, std::nan(""), false, {0.0, 0.05, 0.1});
  const ControllerParams p;
  for (const RunResult& r : runs)
  {
    EXPECT_EQ(r.state, FollowState::Done) << r.failure;
    EXPECT_LT(r.rms, 0.03);
    EXPECT_LT(r.max, 0.08);
    EXPECT_LT(r.stop_error, p.coarse_position_tolerance);
    EXPECT_LE(r.max_speed, p.max_speed + 1e-9);
    EXPECT_LE(r.max_accel, p.max_accel + 1e-6);
    // Reaches cruise speed and so takes about length / speed plus accelerating and braking.
    EXPECT_GT(r.max_speed, 0.95 * p.max_speed);
    EXPECT_LT(r.duration, 8.0 / p.max_speed + 2.0 * p.max_speed / p.max_accel + 3.0);
    // Never beyond the end by more than the localisation error (fix sigma 2 cm).
    EXPECT_LT(r.overshoot, 0.04);
  }
  report("straight 8 m", runs);
}

TEST(FollowerTest, TracksACurvedPathAndSlowsOnIt)
{
  // Straight, a quarter circle of 1.2 m radius sampled every ~0.1 m (as arcs' polylines are), straight.
  std::vector<Point2> path{{0.0, 0.0}, {3.0, 0.0}};
  for (const Point2& p : arc({3.0, 1.2}, 1.2, -M_PI / 2, 0.0, 19))
    path.push_back(p);
  path.push_back({4.2, 4.0});
  const auto runs = runSeeds(path, std::nan(""), false, {0.0, 0.0, 0.0});
  for (const RunResult& r : runs)
  {
    EXPECT_EQ(r.state, FollowState::Done) << r.failure;
    EXPECT_LT(r.rms, 0.04);
    EXPECT_LT(r.max, 0.10);
  }
  report("straight + quarter circle r=1.2 m + straight", runs);

  // On the curve the speed respects the lateral acceleration limit: v^2 / r <= max_lateral_accel.
  ControllerParams p;
  p.max_lateral_accel = 0.1;
  KinematicModel model(3);
  PathFollower follower(p);
  ASSERT_EQ(follower.setPath(path, std::nan(""), false, model.truth), "");
  double max_on_curve = 0.0;
  for (int i = 0; i < 3000 && follower.state() == FollowState::Following; ++i)
  {
    const VelocityCommand c = follower.update(model.truth, 0.04);
    model.step(c, 0.04);
    if (model.truth.x > 3.3 && model.truth.y < 0.9)
      max_on_curve = std::max(max_on_curve, c.v);
  }
  EXPECT_LE(max_on_curve * max_on_curve / 1.2, p.max_lateral_accel * 1.3);
  EXPECT_LT(max_on_curve, 0.9 * p.max_speed);
}

TEST(FollowerTest, TracksAPolylineWithCornersTurningInPlace)
{
  // A 90 degree corner (turn in place), a 25 degree bend (driven through), a U-turn-like 135 degrees.
  const std::vector<Point2> path{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}, {5.5, 3.7}, {5.5, 6.0}, {3.0, 3.5}};
  const auto runs = runSeeds(path, std::nan(""), false, {0.0, 0.0, 0.0});
  for (const RunResult& r : runs)
  {
    EXPECT_EQ(r.state, FollowState::Done) << r.failure;
    EXPECT_LT(r.rms, 0.04);
    EXPECT_LT(r.max, 0.12);
  }
  report("polyline with 90/25/45/135 degree corners", runs);
}

/// How far the footprint (length x width at pose) reaches beyond the floor the task scheduler reserves for driving
/// the polyline (task_scheduler's footprint_shapes.h): along each segment the footprint stretched by the segment,
/// heading along it, and at each inner point the disk a turn in place there covers.
double beyondReservedFloor(const std::vector<Point2>& path, const Pose2& pose, double length, double width)
{
  const double hl = 0.5 * length, hw = 0.5 * width;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  double worst = 0.0;
  for (const double along : {-hl, hl})
    for (const double across : {-hw, hw})
    {
      const Point2 corner{pose.x + c * along - s * across, pose.y + s * along + c * across};
      double inside = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < path.size(); ++i)
      {
        const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y, len = std::hypot(dx, dy);
        const double u = ((corner.x - path[i].x) * dx + (corner.y - path[i].y) * dy) / len;
        const double v = (-(corner.x - path[i].x) * dy + (corner.y - path[i].y) * dx) / len;
        inside = std::min(inside, std::hypot(std::max({0.0, -hl - u, u - len - hl}), std::max(0.0, std::abs(v) - hw)));
        if (i > 0)
          inside = std::min(inside,
                            std::max(0.0, std::hypot(corner.x - path[i].x, corner.y - path[i].y) - std::hypot(hl, hw)));
      }
      worst = std::max(worst, inside);
    }
  return worst;
}

TEST(FollowerTest, StaysOnTheFloorTheSchedulerReserves)
{
  // The task scheduler keeps 0.1 m (ArcSpacing::clearance) between the floor it reserves for vehicles on different
  // resources, modelling a bend as a turn in place at its corner. Rounded on the full look-ahead, a bend swings the
  // footprint out of that floor: 0.14 m at a 0.5 rad lane change (an ODE contact between a vehicle leaving a
  // junction and one waiting beside the lane). Turned on bend_radius at the corner, whatever the bend, the
  // footprint stays within 0.07 m of the reserved floor, localisation and the vehicle's noise included (0.02-0.03 m
  // on a straight line).
  const double length = 0.762, width = 0.635;  // the vehicles' footprint (task_scheduler's ArcSpacing)
  double worst_all = 0.0;
  for (double bend = 0.05; bend < 1.6; bend += 0.05)
  {
    const std::vector<Point2> path{{0.0, 0.0}, {3.0, 0.0}, {3.0 + 2.0 * std::cos(bend), -2.0 * std::sin(bend)}};
    double worst = 0.0;
    for (unsigned seed = 1; seed <= 4; ++seed)
    {
      const RunResult r =
        run(path, std::nan(""), false, seed, {0.0, 0.0, 0.0}, ControllerParams(), 120.0,
            [&](const Pose2& truth) { worst = std::max(worst, beyondReservedFloor(path, truth, length, width)); });
      EXPECT_EQ(r.state, FollowState::Done) << r.failure;
    }
    EXPECT_LT(worst, 0.07) << "bend " << bend << " rad";
    worst_all = std::max(worst_all, worst);
  }
  std::cout << "[ figures  ] footprint beyond the reserved floor, bends 0.1-1.5 rad: <= " << worst_all << " m\n";
}

TEST(FollowerTest, StopsPreciselyAtAStation)
{
  const ControllerParams p;
  const std::vector<Point2> path{{0.0, 0.0}, {3.0, 0.0}, {3.0, 2.5}};
  std::vector<RunResult> runs;
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    // Starting off the path and askew: the approach must straighten out before the station.
    runs.push_back(run(path, M_PI, true, seed, {0.0, 0.08, -0.2}));
    const RunResult& r = runs.back();
    EXPECT_EQ(r.state, FollowState::Done) << r.failure;
    EXPECT_LT(r.stop_error, p.position_tolerance) << "seed " << seed;
    EXPECT_LT(r.heading_error, p.heading_tolerance) << "seed " << seed;
    EXPECT_LT(r.overshoot, p.position_tolerance);
  }
  report("station stop (3 m, corner, 2.5 m, final yaw pi)", runs);
}

TEST(FollowerTest, CorrectsAMissedStationStop)
{
  // A path ending at a point the vehicle reaches well off the line (no room to converge): the
  // follower corrects until within the tolerance.
  const ControllerParams p;
  const std::vector<Point2> path{{0.0, 0.0}, {0.3, 0.0}};
  const RunResult r = run(path, 0.0, true, 5, {0.0, 0.12, 0.0});
  EXPECT_EQ(r.state, FollowState::Done) << r.failure;
  EXPECT_LT(r.stop_error, p.position_tolerance);
  EXPECT_LT(r.heading_error, p.heading_tolerance);
}

TEST(FollowerTest, ExtendingThePathOnTheMoveDoesNotStop)
{
  ControllerParams p;
  PathFollower follower(p);
  Pose2 pose;
  ASSERT_EQ(follower.setPath({{0.0, 0.0}, {4.0, 0.0}}, std::nan(""), false, pose), "");
  double min_speed = 1e9;
  bool extended = false;
  KinematicModel model(1);
  model.velocity_noise = 0.0;
  model.yaw_rate_noise = 0.0;
  for (int i = 0; i < 1000 && follower.state() == FollowState::Following; ++i)
  {
    const VelocityCommand c = follower.update(model.truth, 0.04);
    model.step(c, 0.04);
    if (!extended && model.truth.x > 2.0)
    {
      // The rest of the first path from where the vehicle is, then more.
      ASSERT_EQ(follower.setPath({{model.truth.x, 0.0}, {4.0, 0.0}, {8.0, 0.0}}, std::nan(""), false, model.truth), "");
      extended = true;
    }
    if (extended && model.truth.x < 6.0)
      min_speed = std::min(min_speed, c.v);
  }
  EXPECT_TRUE(extended);
  EXPECT_EQ(follower.state(), FollowState::Done);
  EXPECT_GT(min_speed, 0.9 * p.max_speed);
  EXPECT_NEAR(model.truth.x, 8.0, p.coarse_position_tolerance);
}

TEST(FollowerTest, ProgressRunsAlongThePath)
{
  ControllerParams p;
  PathFollower follower(p);
  KinematicModel model(2);
  ASSERT_EQ(follower.setPath({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, std::nan(""), true, model.truth), "");
  EXPECT_DOUBLE_EQ(follower.length(), 4.0);
  double last = 0.0;
  while (follower.state() == FollowState::Following)
  {
    model.step(follower.update(model.truth, 0.04), 0.04);
    EXPECT_GE(follower.progress(), last - 1e-9);
    last = follower.progress();
    EXPECT_NEAR(follower.remaining(), 4.0 - last, 1e-9);
  }
  EXPECT_EQ(follower.progress(), 4.0);
}

TEST(FollowerTest, BadPathsAreRefused)
{
  PathFollower follower{ControllerParams()};
  EXPECT_NE(follower.setPath({}, 0.0, false, Pose2()), "");
  EXPECT_NE(follower.setPath({{0.0, std::nan("")}}, 0.0, false, Pose2()), "");
  EXPECT_NE(follower.setPath({{1.0, 1.0}}, INFINITY, false, Pose2()), "");
  EXPECT_EQ(follower.state(), FollowState::Idle);
}

TEST(FollowerTest, ASinglePointIsAPathFromTheVehicle)
{
  const ControllerParams p;
  const RunResult r = run({{1.5, 0.5}}, std::nan(""), true, 4, {0.0, 0.0, 0.0});
  EXPECT_EQ(r.state, FollowState::Done) << r.failure;
  EXPECT_LT(r.stop_error, p.position_tolerance);
}

TEST(ControllerTest, RefusesPathsUntilLocalised)
{
  Controller controller{ControllerParams()};
  controller.odometry(0.0, Pose2());
  EXPECT_EQ(controller.followPath(0.0, {{1.0, 0.0}}, 0.0, false).rfind("lost:", 0), 0u);
  controller.poseFix(0.0, Pose2(), Eigen::Matrix3d::Identity() * 1e-4);
  EXPECT_EQ(controller.followPath(0.0, {{1.0, 0.0}}, 0.0, false), "");
}

TEST(ControllerTest, FailsWhenOdometryStops)
{
  ControllerParams p;
  Controller controller(p);
  controller.odometry(0.0, Pose2());
  controller.poseFix(0.0, Pose2(), Eigen::Matrix3d::Identity() * 1e-4);
  ASSERT_EQ(controller.followPath(0.0, {{0.0, 0.0}, {3.0, 0.0}}, std::nan(""), false), "");
  VelocityCommand c;
  for (double t = 0.04; t < 0.4; t += 0.04)
  {
    controller.odometry(t, Pose2());
    c = controller.update(t, 0.04);
  }
  EXPECT_GT(c.v, 0.0);
  for (double t = 0.4; t < 2.0; t += 0.04)
    c = controller.update(t, 0.04);
  EXPECT_EQ(controller.state(), FollowState::Failed);
  EXPECT_EQ(controller.failure().rfind("lost:", 0), 0u) << controller.failure();
  EXPECT_EQ(c.v, 0.0);
}

TEST(ControllerTest, InAFastSimulationOdometryLateInWallTimeIsNotLost)
{
  // 12x: simulated time runs 0.6 s past the last odometry, but only 50 ms of wall time: the message is on its way.
  // Once wall time runs out too, the source is dead.
  ControllerParams p;
  Controller controller(p);
  controller.setWallTime(100.0);
  controller.odometry(0.0, Pose2());
  controller.poseFix(0.0, Pose2(), Eigen::Matrix3d::Identity() * 1e-4);
  ASSERT_EQ(controller.followPath(0.0, {{0.0, 0.0}, {3.0, 0.0}}, std::nan(""), false), "");
  controller.setWallTime(100.05);
  controller.update(0.6, 0.04);
  EXPECT_EQ(controller.state(), FollowState::Following) << controller.failure();
  EXPECT_EQ(controller.followPath(0.6, {{0.0, 0.0}, {3.0, 0.0}}, std::nan(""), false), "");
  controller.setWallTime(100.6);
  controller.update(7.2, 0.04);
  EXPECT_EQ(controller.state(), FollowState::Failed);
  EXPECT_EQ(controller.failure().rfind("lost: no odometry", 0), 0u) << controller.failure();
}

struct Pushed
{
  double blind_m = 0.0;  ///< true distance driven from the push until the estimate was right again
  double stood_s = 0.0;  ///< of that time, how long it stood
};

/// A vehicle driving along 8 m of straight path is pushed 0.4 m sideways at 2 s (its odometry does not see it); it
/// must still reach the end of its path.
Pushed drivenOnAWrongEstimate(const ControllerParams& params)
{
  KinematicModel model(3, Pose2());
  Controller controller(params);
  const double dt = 0.02;
  controller.odometry(0.0, model.odom);
  controller.poseFix(0.0, model.fix(), model.fixCovariance());
  EXPECT_EQ(controller.followPath(0.0, {{0.0, 0.0}, {8.0, 0.0}}, std::nan(""), false), "");
  VelocityCommand cmd;
  Pushed pushed;
  bool done_push = false, wrong = false;
  for (int i = 1; i * dt < 60.0 && controller.state() == FollowState::Following; ++i)
  {
    const double t = i * dt;
    const Pose2 before = model.truth;
    model.step(cmd, dt);
    if (wrong)
      pushed.blind_m += std::hypot(model.truth.x - before.x, model.truth.y - before.y);
    if (!done_push && t >= 2.0)
    {
      model.truth.y += 0.4;
      done_push = wrong = true;
    }
    controller.odometry(t, model.odom);
    if (i % 10 == 0 && controller.poseFix(t, model.fix(), model.fixCovariance()) == Ekf::FixResult::Relocalised)
      wrong = false;
    if (i % 2 == 0)
      cmd = controller.update(t, 2 * dt);
    if (wrong && cmd.v == 0.0 && cmd.w == 0.0)
      pushed.stood_s += dt;
  }
  EXPECT_EQ(controller.state(), FollowState::Done);
  return pushed;
}

TEST(ControllerTest, APushedVehicleStandsUntilItIsRelocalised)
{
  // Fixes at 5 Hz. With both rules, two outliers (0.4 s at 0.5 m/s) start the braking and the third re-localises
  // it; then it drives back onto the path and to its end.
  ControllerParams both;
  const Pushed with_both = drivenOnAWrongEstimate(both);
  EXPECT_LT(with_both.blind_m, 0.35);
  // The hold alone: it stops and stands until the tenth outlier re-localises it.
  ControllerParams hold_only = both;
  hold_only.fix_agree_count = 0;
  const Pushed with_hold = drivenOnAWrongEstimate(hold_only);
  EXPECT_LT(with_hold.blind_m, 0.6);
  EXPECT_GT(with_hold.stood_s, 0.5);
  // Neither: ten refused fixes, 2 s, driven on the wrong estimate.
  ControllerParams neither = hold_only;
  neither.fix_doubt_hold = 0;
  const Pushed with_neither = drivenOnAWrongEstimate(neither);
  EXPECT_GT(with_neither.blind_m, 0.8);
  EXPECT_EQ(with_neither.stood_s, 0.0);
  std::cout << "[ figures  ] pushed 0.4 m, driven on the wrong estimate: " << with_both.blind_m << " m; "
            << with_hold.blind_m << " m with the hold alone (stood " << with_hold.stood_s << " s); "
            << with_neither.blind_m << " m with neither\n";
}

TEST(ControllerTest, FixAgreementAndHoldParamsAreChecked)
{
  ControllerParams p;
  p.fix_agree_count = 1;
  EXPECT_NE(p.validate().find("fix_agree_count"), std::string::npos);
  p.fix_agree_count = 0;
  p.fix_doubt_hold = -1;
  EXPECT_NE(p.validate().find("fix_doubt_hold"), std::string::npos);
}

TEST(ControllerTest, InvalidParamsThrow)
{
  ControllerParams p;
  p.max_speed = -1.0;
  EXPECT_THROW(Controller{p}, std::invalid_argument);
}

}  // namespace
}  // namespace agv_controller
