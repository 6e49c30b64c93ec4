/// libFuzzer harness of the truck order reader: any bytes as one order file's text.
/// OrderError is the documented answer to bad input; anything else escaping, a sanitizer report
/// or a hang is a bug. What parses must keep the promises of truck_order.h.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "mission_planner/truck_order.h"

namespace mpl = mission_planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try
  {
    const mpl::TruckOrder order = mpl::parseTruckOrder(xml, "fuzz.xml");
    int pallets = 0;
    for (std::size_t k = 0; k < order.stops.size(); ++k)
    {
      if (order.stops[k].id != static_cast<int>(k) + 1)
        std::abort();  // stops must run 1..n in order
      for (const mpl::PalletRequest& pallet : order.stops[k].pallets)
      {
        if (pallet.quantity <= 0)
          std::abort();
        pallets += pallet.quantity;
      }
    }
    if (pallets > mpl::kDefaultMaxPalletsPerOrder)
      std::abort();
  }
  catch (const mpl::OrderError&)
  {
  }
  return 0;
}
