#include "warehousim/vehicle_faults.h"

#include <map_processing/fleet.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "warehousim/sim_params.h"

namespace warehousim
{
namespace
{
/// The whole of text as a finite number, or throws naming the entry.
double number(const std::string& text, const std::string& entry)
{
  const std::optional<double> value = warehouse_params::wholeNumber(text);
  if (!value || !std::isfinite(*value))
    throw std::invalid_argument("faults: '" + entry + "': '" + text + "' is not a finite number");
  return *value;
}

std::size_t vehicleOf(const std::string& name, std::size_t vehicles, const std::string& entry)
{
  const std::optional<std::size_t> index = map_processing::vehicleIndex(name, vehicles);
  if (!index)
    throw std::invalid_argument("faults: '" + entry + "': no vehicle '" + name + "' among agv_1..agv_" +
                                std::to_string(vehicles));
  return *index;
}

}  // namespace

std::vector<VehicleFault> parseFaults(const std::string& spec, std::size_t vehicles)
{
  std::vector<VehicleFault> faults;
  std::stringstream entries(spec);
  std::string entry;
  while (std::getline(entries, entry, ','))
  {
    const std::size_t first = entry.find_first_not_of(' ');
    if (first == std::string::npos)
      continue;
    entry = entry.substr(first, entry.find_last_not_of(' ') + 1 - first);
    const std::size_t colon = entry.find(':'), equals = entry.find('=');
    if (colon == std::string::npos || equals == std::string::npos || equals < colon)
      throw std::invalid_argument("faults: '" + entry + "': expected agv_N:slow=FACTOR or agv_N:pause=START+DURATION");
    VehicleFault fault;
    fault.vehicle = vehicleOf(entry.substr(0, colon), vehicles, entry);
    const std::string kind = entry.substr(colon + 1, equals - colon - 1), value = entry.substr(equals + 1);
    if (kind == "slow")
    {
      fault.speed_factor = number(value, entry);
      if (!(fault.speed_factor > 0.0 && fault.speed_factor <= 1.0))
        throw std::invalid_argument("faults: '" + entry + "': the factor must be in (0, 1]");
    }
    else if (kind == "pause" || kind == "offline" || kind == "restart")
    {
      const std::size_t plus = value.find('+');
      if (plus == std::string::npos)
        throw std::invalid_argument("faults: '" + entry + "': expected " + kind + "=START+DURATION");
      const double start = number(value.substr(0, plus), entry), duration = number(value.substr(plus + 1), entry);
      if (start < 0.0 || duration <= 0.0)
        throw std::invalid_argument("faults: '" + entry + "': the start must be >= 0 and the duration > 0");
      (kind == "pause" ? fault.pause_at : kind == "offline" ? fault.offline_at : fault.restart_at) = start;
      (kind == "pause" ? fault.pause_s : kind == "offline" ? fault.offline_s : fault.restart_s) = duration;
    }
    else if (kind == "break")
    {
      fault.break_at = number(value, entry);
      if (fault.break_at < 0.0)
        throw std::invalid_argument("faults: '" + entry + "': the start must be >= 0");
    }
    else
      throw std::invalid_argument("faults: '" + entry + "': unknown kind '" + kind +
                                  "' (slow, pause, offline, break, restart)");
    faults.push_back(fault);
  }
  return faults;
}

}  // namespace warehousim
