#include "task_scheduler/banker_safety.h"

namespace task_scheduler
{
bool BankerSafety::isSafe(FleetState& state, VehicleIndex /*mover*/)
{
  known_ = completion_.run(state) != 0;
  if (known_)
    completion_.unfinished(state, obstacles_);
  return !known_;
}

void BankerSafety::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  completion_.run(state, &finishable);
}

}  // namespace task_scheduler
