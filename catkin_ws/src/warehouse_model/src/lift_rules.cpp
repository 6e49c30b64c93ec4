#include "warehouse_model/lift_rules.h"

namespace warehouse_model
{
std::string liftRefusal(bool up, bool carrying, bool place_serves)
{
  if (up)
    return carrying ? "already carrying a pallet" : place_serves ? "" : "no pallet here";
  return !carrying ? "not carrying a pallet" : place_serves ? "" : "not at a truck";
}

}  // namespace warehouse_model
