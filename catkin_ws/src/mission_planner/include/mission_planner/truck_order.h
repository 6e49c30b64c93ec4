#pragma once
/// Truck order files (one XML file per truck, ARCHITECTURE.md):
/// <truckOrder truck="Truck-1"><stop id="1"><pallet type="A" quantity="2"/>...</stop>...</truckOrder>
#include <stdexcept>
#include <string>
#include <vector>

namespace mission_planner
{
/// Bad order input, located: what() is "file:line: what is wrong" (line 0 when it is the file as a whole).
class OrderError : public std::runtime_error
{
public:
  OrderError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + what)
  {
  }
};

/// PlannerParams::max_pallets_per_order's default: every pallet becomes a mission the planner keeps
/// and plans, so a mistyped quantity must be an error at its line, not exhausted memory.
constexpr int kDefaultMaxPalletsPerOrder = 1000;

struct PalletRequest
{
  std::string type;
  int quantity = 0;
  int line = 0;
};

struct TruckStop
{
  int id = 0;  ///< 1..n; the truck visits stops in id order
  std::vector<PalletRequest> pallets;
  int line = 0;
};

struct TruckOrder
{
  std::string truck;
  std::string file;
  int line = 0;                  ///< of the truckOrder element
  std::vector<TruckStop> stops;  ///< sorted by id: stops[k].id == k + 1
};

/// Parses one order file's text. @throws OrderError (file:line) on malformed XML, a missing or
/// bad attribute, an unknown element, a quantity that is not a positive integer, more than
/// max_pallets_per_order pallets in all, or stop ids that do not run 1..n without gap or duplicate.
TruckOrder parseTruckOrder(const std::string& xml, const std::string& file,
                           int max_pallets_per_order = kDefaultMaxPalletsPerOrder);

/// The order as an order file's text (tinyxml2 escapes the names), for sending it as a file would be:
/// parseTruckOrder(toXml(order), ...) gives back its truck and stops.
std::string toXml(const TruckOrder& order);

/// Reads every *.xml file of a scenario directory, in file-name order.
/// @throws OrderError on any file's error, an empty or unreadable directory, or two files for one truck.
std::vector<TruckOrder> readScenario(const std::string& directory,
                                     int max_pallets_per_order = kDefaultMaxPalletsPerOrder);

}  // namespace mission_planner
