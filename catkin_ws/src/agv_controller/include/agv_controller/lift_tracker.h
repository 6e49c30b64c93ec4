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
  bool busy = false;    ///< travelling
  bool loaded = false;  ///< a pallet is on the lift
  bool ok = true;       ///< the last command was carried out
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

  /// What a new goal needs (request()).
  enum class Take
  {
    Send,     ///< a command must go to the driver: start() has been called
    Adopted,  ///< the command under way (its goal preempted) goes the same way: its answer answers this goal
    Done,     ///< the lift is where it is asked, with (up) or without (down) a pallet: succeeded at once
    Busy      ///< the lift is travelling the other way: refused
  };

  explicit LiftTracker(double timeout_s) : timeout_s_(timeout_s) {}

  /// A goal to raise (up) or lower the lift at time. A repeated goal is idempotent: an on-vehicle client
  /// started again (goto_bridge respawned) sends the LIFT under way once more, and a second command to a
  /// driver still travelling is refused ("lift busy"), one after the first is done fails ("not carrying a
  /// pallet"); either would fail a mission whose pallet is fine.
  Take request(double time, bool up);
  /// The driver's latest state (before or after a command).
  void status(const LiftStatus& status);
  /// Drops the outstanding command (the lift may still move).
  void cancel() { outcome_ = Outcome::Idle; }
  /// The outcome at time; Succeeded and Failed are reported once, then Idle.
  Outcome poll(double time);
  const std::string& reason() const { return reason_; }
  /// The lift may be moving at time: a command not yet answered, or the driver says it travels; true also for a
  /// command whose goal was preempted.
  bool travelling(double time) const;

private:
  /// A command to raise (up) or lower is being sent at time; the next count answers it.
  void start(double time, bool up);

  double timeout_s_;
  bool known_ = false;  ///< a state has been received
  LiftStatus last_;     ///< the latest state
  bool sent_ = false;   ///< a command has been sent (up_ says which way)
  std::uint32_t known_count_ = 0;
  std::uint32_t expected_ = 0;
  bool up_ = false;
  double started_ = 0.0;
  Outcome outcome_ = Outcome::Idle;
  std::string reason_;
};

}  // namespace agv_controller
