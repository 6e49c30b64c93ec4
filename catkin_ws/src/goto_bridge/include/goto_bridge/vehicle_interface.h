#pragma once
/// What the bridge drives: a vehicle that follows paths and lifts. The node implements it with
/// actionlib clients of agv_controller; tests with a fake. Polled: the bridge asks for the status of
/// the latest request each step.
#include <string>
#include <vector>

#include <goto_protocol/message.h>

namespace goto_bridge
{
/// The state of the latest request of a kind.
enum class RequestState
{
  Idle,       ///< none, or stopped
  Active,     ///< sent, not finished (includes not yet started)
  Succeeded,  ///< done as asked
  Failed      ///< could not be done: see the reason
};

class VehicleInterface
{
public:
  virtual ~VehicleInterface() = default;

  /// The vehicle can take commands (its controller is up). The bridge connects to the scheduler
  /// only once it is, so commands never meet a vehicle that cannot execute them.
  virtual bool ready() const { return true; }

  /// Follows points (map frame, m) and stops at the last one; replaces the path being followed
  /// without stopping. final_yaw NaN: any heading. precise: a station stop.
  virtual void followPath(const std::vector<goto_protocol::GotoPoint>& points, double final_yaw, bool precise) = 0;
  /// Drops the path being followed and stops.
  virtual void stopPath() = 0;
  virtual RequestState pathState() const = 0;
  /// Along the latest path from its first point, m.
  virtual double pathProgress() const = 0;
  /// Why the latest path failed: "code: text" (codes as FAULT's: lost, obstacle, station, ...), or text.
  virtual std::string pathFailure() const = 0;

  /// Raises (up) or lowers the lift; the vehicle stands.
  virtual void lift(bool up) = 0;
  virtual RequestState liftState() const = 0;
  /// Why the latest lift failed.
  virtual std::string liftFailure() const = 0;

  /// The vehicle's pose in the map frame; false while unknown (not localised).
  virtual bool pose(goto_protocol::PoseReport& pose) const = 0;
};

}  // namespace goto_bridge
