#include "task_scheduler/verdict.h"

namespace task_scheduler
{
const char* toString(Verdict verdict)
{
  switch (verdict)
  {
    case Verdict::Granted:
      return "granted";
    case Verdict::Occupied:
      return "occupied";
    case Verdict::OppositeDirection:
      return "opposite_direction";
    case Verdict::NotFront:
      return "not_front";
    case Verdict::Unsafe:
      return "unsafe";
    case Verdict::Blocked:
      return "blocked";
    case Verdict::OutOfOrder:
      return "out_of_order";
    case Verdict::InTransition:
      return "in_transition";
    case Verdict::RouteDone:
      return "route_done";
    case Verdict::Offline:
      return "offline";
  }
  return "unknown";
}

}  // namespace task_scheduler
