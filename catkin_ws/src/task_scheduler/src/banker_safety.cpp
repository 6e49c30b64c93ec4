#include "task_scheduler/banker_safety.h"

namespace task_scheduler
{
bool BankerSafety::isSafe(FleetState& state, VehicleIndex /*mover*/)
{
  return completion_.run(state) == 0;
}

void BankerSafety::findFinishable(FleetState& state, std::vector<char>& finishable)
{
  completion_.run(state, &finishable);
}

}  // namespace task_scheduler
