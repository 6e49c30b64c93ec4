#pragma once
/// The on-vehicle end of the GoTo link (goto_protocol/README.md section 7), ROS-free: GOTO and LIFT
/// commands from goto_protocol's GotoClient are queued and executed in order on a VehicleInterface;
/// arrivals, lift results, poses and faults go back. Consecutive GOTOs are chained into one path so
/// the vehicle drives through their junctions; a GOTO with stop=1 or a heading ends the chain with a
/// stop. The link may drop at any time: the vehicle finishes what it has and stops at its end, the
/// client reconnects with back-off and resumes, and the reports kept meanwhile are sent then.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <goto_protocol/client.h>

#include "goto_bridge/bridge_params.h"
#include "goto_bridge/vehicle_interface.h"

namespace goto_bridge
{
/// Worth a log line: what the bridge did and what the link said. level: 0 info, 1 warning.
using BridgeLog = std::function<void(int level, const std::string& text)>;

class Bridge : private goto_protocol::GotoClientHandler
{
public:
  /// @throws std::invalid_argument if params.validate() finds a problem
  Bridge(const BridgeParams& params, VehicleInterface& vehicle, BridgeLog log = BridgeLog());
  ~Bridge() override;

  /// Network work, then one execution step. now: seconds on a steady clock. Nothing happens until
  /// the vehicle is ready() for the first time.
  void poll(double now);

  bool connected() const;
  /// Commands received and not yet started.
  std::size_t queued() const { return queue_.size(); }
  /// A path or lift is being executed.
  bool busy() const { return path_active_ || lift_active_; }
  /// The link, for tests and diagnostics (e.g. disconnect()).
  goto_protocol::GotoClient& client() { return *client_; }

private:
  struct Command
  {
    std::uint64_t seq = 0;
    bool is_lift = false;
    goto_protocol::MoveCommand move;
    bool up = false;
  };
  /// A GOTO inside the path being followed: where along it the GOTO ends.
  struct Leg
  {
    std::uint64_t seq = 0;
    goto_protocol::GotoNodeId node = 0;
    double end_s = 0.0;
  };

  void onConnected(bool resumed) override;
  void onDisconnected(const std::string& reason) override;
  void onRefused(const std::string& reason) override;
  void onGoto(std::uint64_t seq, const goto_protocol::MoveCommand& command) override;
  void onLift(std::uint64_t seq, const goto_protocol::LiftCommand& command) override;
  void onPeerError(std::uint64_t ref, const std::string& reason) override;
  void onNotice(const std::string& text) override;

  void step(double now);
  void checkPath();
  void checkLift();
  /// Appends the queued GOTOs that chain onto the path (up to one with stop=1 or a heading).
  void appendChain();
  /// Sends the path from the current progress on, with the chain appended.
  void sendPath();
  void arrive(const Leg& leg);
  void fault(const std::string& failure);
  /// Forgets every command (new session or fault) and stops the vehicle.
  void dropCommands();
  void log(int level, const std::string& text) const;

  BridgeParams params_;
  VehicleInterface& vehicle_;
  BridgeLog log_;
  std::unique_ptr<goto_protocol::GotoClient> client_;
  std::deque<Command> queue_;
  // The path being followed.
  bool path_active_ = false;
  std::vector<goto_protocol::GotoPoint> points_;
  std::vector<double> s_;    ///< cumulative length at each point
  std::deque<Leg> legs_;     ///< GOTOs of the path not yet reported ARRIVED
  bool chain_open_ = false;  ///< the last GOTO neither stops nor turns: more may be chained on
  double final_yaw_ = 0.0;
  bool precise_ = false;
  // The lift being moved.
  bool lift_active_ = false;
  std::uint64_t lift_seq_ = 0;
  double next_pose_ = 0.0;
  bool pose_now_ = false;
  bool started_ = false;  ///< the vehicle has been ready: the link is up or being kept up
};

}  // namespace goto_bridge
