#include "task_scheduler/report_clock.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace task_scheduler
{
namespace
{
std::string seconds(double s)
{
  std::ostringstream out;
  out.precision(12);
  out << s << " s";
  return out.str();
}

}  // namespace

ReportClock::ReportClock(double tolerance_s) : tolerance_s_(tolerance_s)
{
  if (!(tolerance_s > 0.0 && tolerance_s <= kMaxToleranceS))
    throw std::invalid_argument("report_time_tolerance_s: must be in (0, " + seconds(kMaxToleranceS) + "]");
}

std::string ReportClock::check(const std::string& vehicle, double time, double now) const
{
  if (time < 0.0)
    return "";
  if (!std::isfinite(time) || std::fabs(time - now) > tolerance_s_)
    return "time=" + seconds(time) + " is further than report_time_tolerance_s (" + seconds(tolerance_s_) +
           ") from the scheduler's clock (" + seconds(now) + ")";
  const auto last = last_.find(vehicle);
  if (last != last_.end() && time < last->second)
    return "time=" + seconds(time) + " is before the previous report of " + vehicle + " (" + seconds(last->second) +
           "): report times must not go back";
  return "";
}

void ReportClock::take(const std::string& vehicle, double time)
{
  if (time < 0.0)
    return;
  double& last = last_[vehicle];
  last = std::max(last, time);
  latest_ = std::max(latest_, time);
}

}  // namespace task_scheduler
