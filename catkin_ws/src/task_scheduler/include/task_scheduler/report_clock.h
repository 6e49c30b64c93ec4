#pragma once
/// The times vehicles put on their reports (`time=` of ARRIVED and LIFTED, a simulator's virtual
/// time), checked before the scheduler books anything at them. A vehicle's clock is its own: a
/// wrong one must not move the scheduler's time out of range (a ros::Time of 1e10 s kills the node)
/// nor back and forth.
#include <map>
#include <string>

namespace task_scheduler
{
class ReportClock
{
public:
  /// @param tolerance_s  how far (s) a report's time may be from the scheduler's own clock, > 0
  /// @throws std::invalid_argument if tolerance_s is not in (0, kMaxToleranceS]
  explicit ReportClock(double tolerance_s);

  /// Largest tolerance accepted: keeps any accepted time far inside ros::Time's range (2^32 s).
  static constexpr double kMaxToleranceS = 1e6;

  /// "" if vehicle's report time may be taken, else why not. time < 0: the report has none (always
  /// fine). A time is refused if it is further than the tolerance from now (the scheduler's own
  /// clock, not the reports': they must not drag it along) or before this vehicle's previous time.
  std::string check(const std::string& vehicle, double time, double now) const;
  /// Takes a time check() accepted (a time < 0 is ignored).
  void take(const std::string& vehicle, double time);
  /// The vehicle started a new session (it may have restarted): its next time may be earlier.
  void forget(const std::string& vehicle) { last_.erase(vehicle); }
  /// The latest time taken from any vehicle (0 if none).
  double latest() const { return latest_; }

private:
  double tolerance_s_;
  std::map<std::string, double> last_;  ///< per vehicle, its latest time taken
  double latest_ = 0.0;
};

}  // namespace task_scheduler
