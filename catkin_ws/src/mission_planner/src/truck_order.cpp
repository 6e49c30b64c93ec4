#include "mission_planner/truck_order.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mission_planner
{
namespace
{
/// Strict positive integer: digits only, no sign, no trailing text, no overflow.
bool parsePositive(const char* text, int& value)
{
  if (text == nullptr || *text == '\0')
    return false;
  for (const char* c = text; *c; ++c)
    if (*c < '0' || *c > '9')
      return false;
  errno = 0;
  const long parsed = std::strtol(text, nullptr, 10);
  if (errno == ERANGE || parsed < 1 || parsed > INT_MAX)
    return false;
  value = static_cast<int>(parsed);
  return true;
}

std::string requiredAttribute(const tinyxml2::XMLElement& element, const char* name, const std::string& file)
{
  const char* value = element.Attribute(name);
  if (value == nullptr || std::string(value).empty())
    throw OrderError(file, element.GetLineNum(),
                     std::string("<") + element.Name() + "> needs a non-empty '" + name + "' attribute");
  return value;
}

int positiveAttribute(const tinyxml2::XMLElement& element, const char* name, const std::string& file)
{
  const std::string text = requiredAttribute(element, name, file);
  int value = 0;
  if (!parsePositive(text.c_str(), value))
    throw OrderError(
      file, element.GetLineNum(),
      std::string("<") + element.Name() + "> attribute '" + name + "' must be a positive integer, not '" + text + "'");
  return value;
}

PalletRequest parsePallet(const tinyxml2::XMLElement& element, const std::string& file)
{
  PalletRequest pallet;
  pallet.line = element.GetLineNum();
  pallet.type = requiredAttribute(element, "type", file);
  pallet.quantity = positiveAttribute(element, "quantity", file);
  return pallet;
}

TruckStop parseStop(const tinyxml2::XMLElement& element, const std::string& file)
{
  TruckStop stop;
  stop.line = element.GetLineNum();
  stop.id = positiveAttribute(element, "id", file);
  for (const tinyxml2::XMLElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement())
  {
    if (std::string(child->Name()) != "pallet")
      throw OrderError(file, child->GetLineNum(), std::string("unknown element <") + child->Name() + "> in <stop>");
    stop.pallets.push_back(parsePallet(*child, file));
  }
  if (stop.pallets.empty())
    throw OrderError(file, stop.line, "stop " + std::to_string(stop.id) + " has no pallets");
  return stop;
}

}  // namespace

TruckOrder parseTruckOrder(const std::string& xml, const std::string& file, int max_pallets_per_order)
{
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw OrderError(file, document.ErrorLineNum(), std::string("malformed XML: ") + document.ErrorName());
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "truckOrder")
    throw OrderError(file, root ? root->GetLineNum() : 1, "the root element must be <truckOrder>");

  TruckOrder order;
  order.file = file;
  order.line = root->GetLineNum();
  order.truck = requiredAttribute(*root, "truck", file);
  for (const tinyxml2::XMLElement* child = root->FirstChildElement(); child; child = child->NextSiblingElement())
  {
    if (std::string(child->Name()) != "stop")
      throw OrderError(file, child->GetLineNum(),
                       std::string("unknown element <") + child->Name() + "> in <truckOrder>");
    order.stops.push_back(parseStop(*child, file));
  }
  if (order.stops.empty())
    throw OrderError(file, order.line, "truck " + order.truck + " has no stops");
  long long pallets = 0;
  for (const TruckStop& stop : order.stops)
    for (const PalletRequest& pallet : stop.pallets)
    {
      pallets += pallet.quantity;
      if (pallets > max_pallets_per_order)
        throw OrderError(file, pallet.line,
                         "quantity " + std::to_string(pallet.quantity) + " exceeds max_pallets_per_order (" +
                           std::to_string(max_pallets_per_order) + "): " + order.truck +
                           "'s order would have at least " + std::to_string(pallets) +
                           " pallets, each a mission the planner keeps and plans (raise the parameter if the order "
                           "is real)");
    }

  std::map<int, int> line_of_stop;
  for (const TruckStop& stop : order.stops)
    if (!line_of_stop.emplace(stop.id, stop.line).second)
      throw OrderError(file, stop.line,
                       "duplicate stop id " + std::to_string(stop.id) + " (first at line " +
                         std::to_string(line_of_stop[stop.id]) + ")");
  std::sort(order.stops.begin(), order.stops.end(), [](const TruckStop& a, const TruckStop& b) { return a.id < b.id; });
  for (std::size_t k = 0; k < order.stops.size(); ++k)
    if (order.stops[k].id != static_cast<int>(k + 1))
      throw OrderError(file, order.stops[k].line,
                       "stop ids must run 1.." + std::to_string(order.stops.size()) + " without gaps; stop " +
                         std::to_string(k + 1) + " is missing");
  return order;
}

std::vector<TruckOrder> readScenario(const std::string& directory, int max_pallets_per_order)
{
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(directory, error))
    throw OrderError(directory, 0, "not a readable directory");
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, error))
    if (entry.is_regular_file() && entry.path().extension() == ".xml")
      files.push_back(entry.path());
  if (error)
    throw OrderError(directory, 0, "cannot list: " + error.message());
  if (files.empty())
    throw OrderError(directory, 0, "no truck order (*.xml) files");
  std::sort(files.begin(), files.end());

  std::vector<TruckOrder> orders;
  std::map<std::string, std::string> file_of_truck;
  for (const fs::path& path : files)
  {
    std::ifstream in(path);
    if (!in)
      throw OrderError(path.string(), 0, "cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    TruckOrder order = parseTruckOrder(text.str(), path.string(), max_pallets_per_order);
    const auto [it, inserted] = file_of_truck.emplace(order.truck, path.string());
    if (!inserted)
      throw OrderError(path.string(), order.line,
                       "a second order for " + order.truck + " (first in " + it->second + ")");
    orders.push_back(std::move(order));
  }
  return orders;
}

std::string toXml(const TruckOrder& order)
{
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("truckOrder");
  root->SetAttribute("truck", order.truck.c_str());
  doc.InsertEndChild(root);
  for (const TruckStop& stop : order.stops)
  {
    tinyxml2::XMLElement* element = root->InsertNewChildElement("stop");
    element->SetAttribute("id", stop.id);
    for (const PalletRequest& pallet : stop.pallets)
    {
      tinyxml2::XMLElement* request = element->InsertNewChildElement("pallet");
      request->SetAttribute("type", pallet.type.c_str());
      request->SetAttribute("quantity", pallet.quantity);
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace mission_planner
