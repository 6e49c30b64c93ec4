#pragma once
/// What the ode_simulator node does, without ROS: the World of its map and fleet, the cmd_vel watchdog, lift
/// answers in command order, the sensor schedule, pose-fix noise and the rule that holds simulated time for a
/// lagging controller. Simulated time is the World's, advanced by step(); wall time is passed in. The node turns
/// messages into calls, Outputs into messages, and sleeps.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ode_simulator/node_params.h"
#include "ode_simulator/world.h"

namespace ode_simulator
{
/// A vehicle's wheel odometry and true state at one instant.
struct Odometry
{
  Pose2 odom;  ///< in the odometry frame (World::odomPose)
  Twist2 odom_twist;
  Pose2 truth;  ///< in the map frame
  Twist2 true_twist;
};

/// What a vehicle's lift_state says.
struct LiftReport
{
  std::size_t vehicle = 0;
  /// Commands answered: the first report whose count reaches n carries the answer to command n.
  std::uint32_t command_count = 0;
  /// up, busy, loaded and pallet_type as the World had them when reported; ok and reason are the answer to
  /// command command_count (ok and no reason before the first).
  LiftState lift;
};

/// What is due to publish at one instant, in the order the node publishes it.
struct Outputs
{
  double time = 0.0;
  std::vector<LiftReport> lift_reports;  ///< answers in command order, then a change of the lift
  std::vector<Collision> collisions;
  std::vector<PalletEvent> pallet_events;
  std::vector<Odometry> odometry;  ///< every vehicle's when odometry is due (odom_rate_hz), else empty
  std::vector<Pose2> pose_fixes;   ///< every vehicle's true pose plus noise when due (pose_fix_rate_hz), else empty
  bool scans = false;              ///< scans are due (laser_rate_hz, if laser): World::scan for those listened to
  bool clock = false;              ///< the clock is due (clock_rate_hz; 0: every step)
  bool markers = false;            ///< drawings are due (Simulation::kMarkersRateHz)
};

/// "" if a lane graph built for footprint fits a world of these parameters (the same vehicle and load), else
/// what differs, naming both sides' parameters.
std::string footprintMismatch(const map_processing::VehicleFootprint& lanes, const WorldParams& world);

class Simulation
{
public:
  /// Drawings for rviz per simulated second.
  static constexpr double kMarkersRateHz = 5.0;

  /// The lag rule's answer for the next step (see NodeParams::max_control_lag_s).
  enum class Hold
  {
    None,    ///< no controller lags: step
    Wait,    ///< one lags: take its messages and ask again
    Expired  ///< one has lagged control_wait_timeout_s of wall time: step anyway (it may have died)
  };

  /// The World of params.map. lanes: the lane graph the control side plans on (map_processing's, as published),
  /// which gives the stations and the vehicles' start poses (startPoses, params.vehicles of them); it must be
  /// built for this world's vehicle and pallet (its footprint), else the scheduler's spacing would not be what
  /// the vehicles here cover.
  /// @throws std::invalid_argument (parameters, a graph for another footprint, no room for the vehicles),
  /// std::runtime_error (the map).
  Simulation(const NodeParams& params, const map_processing::LaneGraph& lanes);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const NodeParams& params() const { return params_; }
  const World& world() const { return *world_; }
  double time() const { return world_->time(); }

  /// A velocity command now. false (and ignored) if not finite. The vehicle stops when cmd_vel_timeout_s of
  /// simulated time pass without another.
  bool command(std::size_t v, Twist2 twist);
  /// A lift command now. A vehicle's commands are numbered 1, 2, ... as they come (LiftReport::command_count).
  void lift(std::size_t v, bool up);
  /// A stamp of the controller's heartbeat (simulated s); the latest counts.
  void heartbeat(std::size_t v, double stamp);

  /// What vehicle v's lift_state says now.
  const LiftReport& liftReport(std::size_t v) const { return vehicles_.at(v).report; }

  /// What is due at time 0: call once, before the first step.
  Outputs start();
  /// The lag rule at wall time wall_s (s, monotonic; the node passes the time since its loop started). After
  /// Expired one step goes; a controller still lagging then holds time again, up to the timeout each time.
  Hold hold(double wall_s);
  /// Whether a vehicle's controller lags behind simulated time by more than max_control_lag_s (its last
  /// heartbeat's stamp; a vehicle without any does not count).
  bool controllerLags() const;
  /// Advances the world by step_s and returns what is due then.
  Outputs step();
  /// max_time_s has passed.
  bool finished() const;
  /// Wall seconds to wait at wall time wall_s (since the loop started) to keep real_time_factor's pace; 0 when
  /// behind it or as fast as possible (real_time_factor 0).
  double pacingDelay(double wall_s) const;

private:
  /// An output on simulated time: due at 0, period, 2 period, ... (an instant within 1e-9 s counts, against the
  /// rounding of summed steps). Period 0: every instant.
  struct Periodic
  {
    double next = 0.0;
    bool due(double now, double period);
  };
  struct Vehicle
  {
    double last_cmd = -1.0;   ///< simulated time of the last cmd_vel; < 0: none, or timed out
    double heartbeat = -1.0;  ///< stamp of the controller's last heartbeat; < 0: none yet
    std::uint32_t received = 0;
    std::map<std::uint32_t, LiftResult> unanswered;  ///< results not reported yet, by command number
    LiftReport report;
  };

  /// The watchdog, the lift answers and the schedule at the world's time.
  Outputs collect();
  void stopSilentVehicles(double now);
  void reportLifts(std::vector<LiftReport>& reports);
  std::vector<Pose2> poseFixes();

  NodeParams params_;
  std::unique_ptr<World> world_;
  std::vector<Vehicle> vehicles_;
  std::mt19937 rng_;
  Periodic odom_, fix_, scan_, clock_, markers_;
  std::optional<double> lagging_since_;  ///< wall time the current wait began
};

}  // namespace ode_simulator
