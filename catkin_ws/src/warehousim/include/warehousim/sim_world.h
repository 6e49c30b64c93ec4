#pragma once
/// The discrete-time world of warehousim: vehicles following the paths they are sent, lifting
/// pallets at stations, loading stations producing pallets, trucks counting them. Virtual time,
/// fixed step, deterministic.
#include <map_processing/fleet.h>
#include <map_processing/lane_graph.h>
#include <warehouse_model/delivery.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "warehousim/footprint.h"
#include "warehousim/sim_params.h"

namespace warehousim
{
using map_processing::NodeId;

/// A GoTo command: follow path to the target node (queued behind earlier ones).
struct PathCommand
{
  NodeId target = map_processing::kNoNode;
  map_processing::Polyline path;  ///< from (about) the vehicle's position to the target
  bool stop = false;              ///< stop precisely at the end (a station)
  std::uint64_t ref = 0;          ///< the command's sequence number, echoed in its Arrived event
};

struct SimEvent
{
  enum class Kind
  {
    Arrived,  ///< reached the end of a PathCommand
    Lifted    ///< a lift command finished (ok) or was refused
  };
  Kind kind = Kind::Arrived;
  std::size_t vehicle = 0;
  NodeId node = map_processing::kNoNode;
  std::uint64_t ref = 0;
  bool up = false;
  bool ok = false;
  std::string reason;       ///< refused lifts
  std::string pallet_type;  ///< lifts
  int pallet = -1;          ///< pallet id, lifts
  double time = 0.0;
};

class SimWorld
{
public:
  /// Vehicle i starts at the i-th dock, facing along its first arc.
  /// @throws std::invalid_argument if params are invalid (faults included) or there are more vehicles than docks.
  SimWorld(const map_processing::LaneGraph& graph, const SimParams& params, std::size_t vehicles);

  std::size_t vehicleCount() const { return vehicles_.size(); }
  std::string vehicleName(std::size_t v) const { return map_processing::vehicleName(v); }
  /// The vehicle named so, if there is one.
  std::optional<std::size_t> vehicleIndex(const std::string& name) const;
  NodeId dock(std::size_t v) const { return vehicles_.at(v).dock; }

  /// Queues a path. The first one after a restart() is joined where it passes nearest the vehicle (as goto_bridge
  /// joins a path), not driven from its start.
  void goTo(std::size_t v, PathCommand command);
  void lift(std::size_t v, bool up, std::uint64_t ref);
  /// The vehicle's bridge restarts (vehicle_faults.h restart=): it stops where it is and forgets the commands it
  /// had not finished, a lift under way included; what it reported stays reported.
  void restart(std::size_t v);

  /// Advances virtual time by one step; returns what finished during it.
  std::vector<SimEvent> step();

  double now() const { return now_; }
  /// Where v is, with its load if it carries one (the larger of vehicle and load).
  Footprint footprint(std::size_t v) const;
  NodeId lastNode(std::size_t v) const { return vehicles_.at(v).last_node; }
  double distance(std::size_t v) const { return vehicles_.at(v).distance; }
  /// Whether it has nothing left to do: no path queued, no lift under way.
  bool still(std::size_t v) const;
  bool loaded(std::size_t v) const { return vehicles_.at(v).pallet >= 0; }
  /// Virtual time of the last change of anyone's position, heading or lift.
  double lastActivity() const { return last_activity_; }
  const std::vector<warehouse_model::Delivery>& deliveries() const { return deliveries_; }
  /// One line per vehicle: where it stands and whom it is stopped behind (for a deadlock's report).
  std::vector<std::string> describe() const;

private:
  struct Lift
  {
    bool active = false;
    bool up = false;
    std::uint64_t ref = 0;
    double done_at = 0.0;  ///< when it finishes; a pick waits for the pallet to appear first
  };
  struct Vehicle
  {
    NodeId dock = map_processing::kNoNode;
    NodeId last_node = map_processing::kNoNode;
    map_processing::Pose2 pose;
    std::vector<PathCommand> queue;  ///< front is being followed
    std::size_t next_point = 0;      ///< in queue.front().path
    Lift lift;
    int pallet = -1;
    std::string pallet_type;
    double distance = 0.0;
    bool turning = false;  ///< turned in place in its last step (at a bend or a node)
    /// The vehicle it last stopped behind (SIZE_MAX: none): it keeps following it round a bend.
    std::size_t following = SIZE_MAX;
    /// The last point of its path it reached: the start of the segment it drives (its lane).
    map_processing::Point2 passed;
    double speed_factor = 1.0;                      ///< of speed and yaw rate (vehicle_faults.h)
    std::vector<std::pair<double, double>> pauses;  ///< [from, until) of virtual time it stands still
    bool rejoin = false;                            ///< restarted: joins its next path where it is nearest
    double v = 0.0;                                 ///< m/s it drives at now (SimParams::accel > 0)
    double w = 0.0;                                 ///< rad/s it turns in place at now (SimParams::yaw_accel > 0)
  };
  struct Station
  {
    NodeId node = map_processing::kNoNode;
    double available_at = 0.0;  ///< a pallet is there from this time on, until taken
    bool taken = false;
  };

  void move(std::size_t v, std::vector<SimEvent>& events);
  /// With accel > 0: the fastest v may drive now (up to speed) and still brake, along its queued paths, for the
  /// stop at their end and for each bend ahead: to 0 at one it turns in place at, to bend_speed at one sharper
  /// than bend_angle.
  double brakingLimit(std::size_t v, double speed) const;
  bool paused(std::size_t v) const;
  void finishLift(std::size_t v, std::vector<SimEvent>& events);
  /// The vehicle v must stop behind to move in direction, SIZE_MAX if none.
  std::size_t blocker(std::size_t v, map_processing::Point2 direction) const;
  /// Whether v drives on at the end of its segment within 45 degrees of straight on (no stop, no turn).
  bool continuesStraight(std::size_t v) const;
  Station* stationAt(std::size_t v);

  const map_processing::LaneGraph& graph_;
  SimParams params_;
  std::vector<Vehicle> vehicles_;
  std::vector<Station> loading_;
  std::vector<warehouse_model::Delivery> deliveries_;
  /// The clock counts whole nanoseconds, and now_ is what ros::Time::toSec() makes of them: the scheduler
  /// behind ROS (time from /clock) then computes with the very doubles the batch run does, and a tie in its
  /// planning breaks the same way in both (a sum of 0.05 s steps would differ from it in the last bits).
  std::int64_t now_ns_ = 0;
  double now_ = 0.0;
  double last_activity_ = 0.0;
  int next_pallet_ = 0;
};

}  // namespace warehousim
