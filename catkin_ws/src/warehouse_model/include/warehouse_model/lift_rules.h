#pragma once
/// Whether a vehicle may lift or lower a pallet where it stands: the rules and refusal reasons both
/// simulators apply (the reasons reach the scheduler in LIFTED ok=0 reports).
#include <string>

namespace warehouse_model
{
/// Why the lift is refused, "" if it may be done. up: lifting (a pallet must be here and none carried),
/// else lowering (one must be carried and a truck must be here). place_serves: a pallet is here to take
/// (up) or a truck is here to take one (down).
std::string liftRefusal(bool up, bool carrying, bool place_serves);

}  // namespace warehouse_model
