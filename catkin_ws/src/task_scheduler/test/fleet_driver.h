#pragma once
// Drives a Supervisor's vehicles along their routes in a random order, as the vehicles would: a vehicle in
// transition finishes entering its stage (advance), any other asks for its next stage (request).
#include <functional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "task_scheduler/supervisor.h"

namespace task_scheduler
{
/// gtest prints verdicts by name.
inline void PrintTo(Verdict verdict, std::ostream* out)
{
  *out << toString(verdict);
}

namespace testing
{
struct DriveResult
{
  bool completed = false;  ///< every route done, nobody in transition
  bool stalled = false;    ///< nobody could act although some route is not done: a deadlock
  std::size_t events = 0;
  std::vector<std::string> violations;  ///< first invariant violations seen, if any
};

/// One random action: advances a vehicle in transition or requests for one that is not done. Returns whether the
/// vehicle acted (advanced or was granted).
inline bool actOnce(Supervisor& supervisor, const std::string& id, double now)
{
  if (supervisor.inTransition(id))
  {
    supervisor.advance(id, now);
    return true;
  }
  if (supervisor.routeDone(id))
    return false;
  return supervisor.request(id, now) == Verdict::Granted;
}

/// Runs until every route is done or nobody can act. check is called after every event.
inline DriveResult driveToCompletion(Supervisor& supervisor, const std::vector<std::string>& ids, std::mt19937& rng,
                                     double& now, const std::function<void(const Supervisor&)>& check = {},
                                     std::size_t max_events = 1000000)
{
  DriveResult result;
  std::vector<std::string> untried = ids;
  while (result.events < max_events)
  {
    bool all_done = true;
    for (const auto& id : ids)
      all_done = all_done && supervisor.routeDone(id) && !supervisor.inTransition(id);
    if (all_done)
    {
      result.completed = true;
      return result;
    }
    if (untried.empty())
    {
      result.stalled = true;
      return result;
    }
    std::uniform_int_distribution<std::size_t> pick(0, untried.size() - 1);
    const std::size_t k = pick(rng);
    const std::string id = untried[k];
    now += 0.5;
    const bool acted = actOnce(supervisor, id, now);
    const bool granted_others = !supervisor.takeGrants().empty();
    ++result.events;
    if (result.violations.empty())
      result.violations = supervisor.invariantViolations();
    if (check)
      check(supervisor);
    if (acted || granted_others)
      untried = ids;
    else
      untried.erase(untried.begin() + static_cast<std::ptrdiff_t>(k));
  }
  return result;
}

}  // namespace testing
}  // namespace task_scheduler
