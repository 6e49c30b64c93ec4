#include "warehousim/lock_step.h"

#include <algorithm>

namespace warehousim
{
bool statesCaughtUp(const StatesView& states, const std::vector<LinkView>& links)
{
  if (states.revision == 0 || states.answered < states.revision || states.status_answers < states.answered ||
      states.vehicles.size() != links.size())
    return false;
  for (const LinkView& link : links)
  {
    const auto state = std::find_if(states.vehicles.begin(), states.vehicles.end(),
                                    [&](const StateView& s) { return s.vehicle == link.vehicle; });
    if (state == states.vehicles.end() || state->reports != link.reports)
      return false;
    if (link.down)  // no session: its commands count for none
    {
      if (state->online && !state->fault)  // shown offline, or retired for its silence
        return false;
      continue;
    }
    if (state->commands != link.commands || (link.connected && !state->online) || (link.broken && !state->fault))
      return false;
  }
  return true;
}

}  // namespace warehousim
