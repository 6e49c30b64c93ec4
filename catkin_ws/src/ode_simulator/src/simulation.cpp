#include "ode_simulator/simulation.h"

#include <map_processing/floorplan_reader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ode_simulator
{
namespace
{
/// What a report shows of the lift itself (its ok and reason are the answer's, not the World's last result).
bool sameLift(const LiftState& a, const LiftState& b)
{
  return a.up == b.up && a.busy == b.busy && a.loaded == b.loaded && a.pallet_type == b.pallet_type;
}

}  // namespace

bool Simulation::Periodic::due(double now, double period)
{
  if (now < next - 1e-9)
    return false;
  next += period;
  return true;
}

std::string footprintMismatch(const map_processing::VehicleFootprint& lanes, const WorldParams& world)
{
  const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-6; };
  if (!differs(lanes.vehicle_length, world.chassis_length_m) && !differs(lanes.vehicle_width, world.chassis_width_m) &&
      !differs(lanes.load_length, world.pallet_length_m) && !differs(lanes.load_width, world.pallet_width_m))
    return "";
  const auto size = [](double length, double width)
  {
    char text[64];
    std::snprintf(text, sizeof text, "%.3f x %.3f m", length, width);
    return std::string(text);
  };
  return "the lane graph is built for a " + size(lanes.vehicle_length, lanes.vehicle_width) + " vehicle with a " +
         size(lanes.load_length, lanes.load_width) + " load (map_processing's vehicle_length ... load_width), " +
         "this world's vehicles are " + size(world.chassis_length_m, world.chassis_width_m) + " with " +
         size(world.pallet_length_m, world.pallet_width_m) + " pallets (chassis_length_m ... pallet_width_m): " +
         "give both the same vehicle and load (warehouse.launch's pallet_length, pallet_width)";
}

Simulation::Simulation(const NodeParams& params, const map_processing::LaneGraph& lanes)
  : params_(params), rng_(static_cast<std::uint32_t>(params.world.seed))
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(invalid);
  const std::string mismatch = footprintMismatch(lanes.footprint(), params.world);
  if (!mismatch.empty())
    throw std::invalid_argument(mismatch);
  const map_processing::Floorplan plan = map_processing::readFloorplan(params.map);
  world_ =
    std::make_unique<World>(plan, lanes, params.world, startPoses(lanes, static_cast<std::size_t>(params.vehicles)));
  vehicles_.resize(world_->vehicleCount());
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    vehicles_[v].report.vehicle = v;
    vehicles_[v].report.lift = world_->liftState(v);
  }
}

Simulation::~Simulation() = default;

bool Simulation::command(std::size_t v, Twist2 twist)
{
  if (!std::isfinite(twist.linear) || !std::isfinite(twist.angular))
    return false;
  world_->setTwist(v, twist);
  vehicles_.at(v).last_cmd = world_->time();
  return true;
}

void Simulation::lift(std::size_t v, bool up)
{
  world_->lift(v, up, ++vehicles_.at(v).received);
}

void Simulation::heartbeat(std::size_t v, double stamp)
{
  Vehicle& vehicle = vehicles_.at(v);
  vehicle.heartbeat = std::max(vehicle.heartbeat, stamp);  // messages may come out of order
}

Outputs Simulation::start()
{
  return collect();
}

bool Simulation::controllerLags() const
{
  if (params_.max_control_lag_s <= 0.0)
    return false;
  for (const Vehicle& vehicle : vehicles_)
    if (vehicle.heartbeat >= 0.0 && world_->time() - vehicle.heartbeat > params_.max_control_lag_s)
      return true;
  return false;
}

Simulation::Hold Simulation::hold(double wall_s)
{
  if (!controllerLags())
  {
    lagging_since_.reset();
    return Hold::None;
  }
  if (!lagging_since_)
    lagging_since_ = wall_s;
  if (wall_s - *lagging_since_ < params_.control_wait_timeout_s)
    return Hold::Wait;
  lagging_since_.reset();
  return Hold::Expired;
}

Outputs Simulation::step()
{
  world_->step(params_.world.step_s);
  return collect();
}

bool Simulation::finished() const
{
  return params_.max_time_s > 0.0 && world_->time() >= params_.max_time_s;
}

double Simulation::pacingDelay(double wall_s) const
{
  const double rtf = params_.world.real_time_factor;
  return rtf > 0.0 ? std::max(0.0, world_->time() / rtf - wall_s) : 0.0;
}

Outputs Simulation::collect()
{
  const WorldParams& p = params_.world;
  Outputs out;
  out.time = world_->time();
  stopSilentVehicles(out.time);
  reportLifts(out.lift_reports);
  out.collisions = world_->takeCollisions();
  out.pallet_events = world_->takePalletEvents();
  if (odom_.due(out.time, 1.0 / p.odom_rate_hz))
    for (std::size_t v = 0; v < vehicles_.size(); ++v)
      out.odometry.push_back({world_->odomPose(v), world_->odomTwist(v), world_->truePose(v), world_->trueTwist(v)});
  if (fix_.due(out.time, 1.0 / p.pose_fix_rate_hz))
    out.pose_fixes = poseFixes();
  out.scans = p.laser && scan_.due(out.time, 1.0 / p.laser_rate_hz);
  out.clock = clock_.due(out.time, params_.clock_rate_hz > 0.0 ? 1.0 / params_.clock_rate_hz : 0.0);
  out.markers = markers_.due(out.time, 1.0 / kMarkersRateHz);
  return out;
}

void Simulation::stopSilentVehicles(double now)
{
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    Vehicle& vehicle = vehicles_[v];
    if (vehicle.last_cmd >= 0.0 && now - vehicle.last_cmd > params_.world.cmd_vel_timeout_s)
    {
      world_->setTwist(v, {0.0, 0.0});
      vehicle.last_cmd = -1.0;
    }
  }
}

void Simulation::reportLifts(std::vector<LiftReport>& reports)
{
  // The World answers a "lift busy" at once and a carried-out command lift_time_s later, so a later command can be
  // answered first. A report's command_count n must carry the answer to command n: results wait for those before.
  for (const LiftResult& r : world_->takeLiftResults())
    vehicles_[r.vehicle].unanswered[static_cast<std::uint32_t>(r.ref)] = r;
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    Vehicle& vehicle = vehicles_[v];
    LiftReport& report = vehicle.report;
    bool answered = false;
    for (auto it = vehicle.unanswered.find(report.command_count + 1); it != vehicle.unanswered.end();
         it = vehicle.unanswered.find(report.command_count + 1))
    {
      ++report.command_count;
      report.lift = world_->liftState(v);
      report.lift.ok = it->second.ok;
      report.lift.reason = it->second.reason;
      vehicle.unanswered.erase(it);
      reports.push_back(report);
      answered = true;
    }
    const LiftState& state = world_->liftState(v);
    if (!answered && !sameLift(state, report.lift))
    {
      report.lift.up = state.up;
      report.lift.busy = state.busy;
      report.lift.loaded = state.loaded;
      report.lift.pallet_type = state.pallet_type;
      reports.push_back(report);
    }
  }
}

std::vector<Pose2> Simulation::poseFixes()
{
  // Fresh distributions at each instant (one keeps a spare draw), x, y and yaw drawn vehicle by vehicle: this order
  // is what makes a seed's fixes the ones it has always given.
  std::normal_distribution<double> position_noise(0.0, params_.world.pose_fix_noise_m);
  std::normal_distribution<double> yaw_noise(0.0, params_.world.pose_fix_noise_rad);
  std::vector<Pose2> fixes;
  for (std::size_t v = 0; v < vehicles_.size(); ++v)
  {
    const Pose2 truth = world_->truePose(v);
    Pose2 fix;
    fix.x = truth.x + position_noise(rng_);
    fix.y = truth.y + position_noise(rng_);
    fix.yaw = truth.yaw + yaw_noise(rng_);
    fixes.push_back(fix);
  }
  return fixes;
}

}  // namespace ode_simulator
