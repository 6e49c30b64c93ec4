#pragma once
/// The supervisor's answer to a vehicle asking for its next stage.
#include <cstdint>

namespace task_scheduler
{
enum class Verdict : std::uint8_t
{
  Granted,            ///< the vehicle may enter its next stage
  Occupied,           ///< the next resource is at capacity
  OppositeDirection,  ///< the next arc holds vehicles travelling the other way
  NotFront,           ///< another vehicle is ahead on the same arc
  Unsafe,             ///< the move would leave a state the safety test cannot show deadlock-free
  Blocked,            ///< the vehicle cannot finish its route while an offline vehicle is in the way: reroute it
  OutOfOrder,         ///< a visit planned before the vehicle's own on the next resource has not passed yet (tpg)
  InTransition,       ///< the vehicle has not yet entered (advance()) the stage it was granted
  RouteDone,          ///< the vehicle is at the end of its route
  Offline             ///< the vehicle is offline
};

/// "granted", "occupied", "opposite_direction", ...
const char* toString(Verdict verdict);

/// Whether a denied vehicle waits for the supervisor (joins the waiting list) rather than being wrong to ask.
inline bool isWait(Verdict verdict)
{
  return verdict == Verdict::Occupied || verdict == Verdict::OppositeDirection || verdict == Verdict::NotFront ||
         verdict == Verdict::Unsafe || verdict == Verdict::Blocked || verdict == Verdict::OutOfOrder;
}

}  // namespace task_scheduler
