#pragma once
/// Which LiftState answers a LiftCommand (warehouse_msgs/LiftState: the first state whose
/// command_count has reached the command), and whether the lift did what was asked. ROS-free.
#include <cstdint>
#include <string>

namespace agv_controller
{
/// The fields of a LiftState that matter here.
struct LiftStatus
{
  std::uint32_t command_count = 0;  ///< LiftCommands the driver has received
  bool up = false;
  bool busy = false;  ///< travelling
  bool ok = true;     ///< the last command was carried out
  std::string reason;
};

class LiftTracker
{
public:
  enum class Outcome
  {
    Idle,       ///< no command outstanding
    Pending,    ///< waiting for the driver
    Succeeded,  ///< the lift is up (down) as asked
    Failed      ///< refused, or no answer in time: see reason()
  };

  explicit LiftTracker(double timeout_s) : timeout_s_(timeout_s) {}

  /// The driver's latest state (before or after a command).
  void status(const LiftStatus& status);
  /// A command to raise (up) or lower is being sent at time; the next count answers it.
  void start(double time, bool up);
  /// Drops the outstanding command (the lift may still move).
  void cancel() { outcome_ = Outcome::Idle; }
  /// The outcome at time; Succeeded and Failed are reported once, then Idle.
  Outcome poll(double time);
  const std::string& reason() const { return reason_; }
  bool active() const { return outcome_ == Outcome::Pending; }

private:
  double timeout_s_;
  std::uint32_t known_count_ = 0;
  std::uint32_t expected_ = 0;
  bool up_ = false;
  double started_ = 0.0;
  Outcome outcome_ = Outcome::Idle;
  std::string reason_;
};

}  // namespace agv_controller
