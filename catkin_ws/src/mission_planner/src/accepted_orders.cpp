#include "mission_planner/accepted_orders.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace mission_planner
{
namespace
{
/// word as a whole T (no sign for sizes, nothing after it).
template <typename T>
bool parseWhole(const std::string& word, T& value)
{
  if (std::is_unsigned<T>::value && !word.empty() && word[0] == '-')
    return false;
  std::istringstream in(word);
  return static_cast<bool>(in >> value) && in.peek() == std::char_traits<char>::eof();
}
}  // namespace

void appendAcceptedOrder(const std::string& path, const SubmittedOrder& order)
{
  std::ofstream out(path, std::ios::app | std::ios::binary);
  if (!out)
    throw std::runtime_error(path + ": cannot open to keep an accepted order");
  out.precision(17);  // the time read back is the time written
  out << "order " << order.source.size() << " " << order.xml.size() << " " << order.accepted_s << "\n"
      << order.source << order.xml << "\n";
  out.flush();
  if (!out)
    throw std::runtime_error(path + ": cannot write an accepted order");
}

std::vector<SubmittedOrder> readAcceptedOrders(const std::string& path, std::string* warning)
{
  std::vector<SubmittedOrder> orders;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return orders;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  while (at < text.size())
  {
    const std::size_t end_of_header = text.find('\n', at);
    const auto cut = [&]
    {
      if (warning)
        *warning = path + ": the last record, from byte " + std::to_string(at) + ", is cut short: left out";
      return orders;
    };
    if (end_of_header == std::string::npos)
      return cut();
    std::istringstream header(text.substr(at, end_of_header - at));
    std::vector<std::string> words{std::istream_iterator<std::string>(header), std::istream_iterator<std::string>()};
    std::size_t source_size = 0, xml_size = 0;
    double accepted_s = 0.0;
    if ((words.size() != 3 && words.size() != 4) || words[0] != "order" || !parseWhole(words[1], source_size) ||
        !parseWhole(words[2], xml_size) || (words.size() == 4 && !parseWhole(words[3], accepted_s)))
      throw std::runtime_error(path + ": not a record of accepted orders at byte " + std::to_string(at));
    const std::size_t body = end_of_header + 1;
    if (source_size > text.size() || xml_size > text.size() || body + source_size + xml_size + 1 > text.size())
      return cut();
    if (text[body + source_size + xml_size] != '\n')
      throw std::runtime_error(path + ": a record of accepted orders does not end where it says, at byte " +
                               std::to_string(body + source_size + xml_size));
    orders.push_back({text.substr(body, source_size), text.substr(body + source_size, xml_size), accepted_s});
    at = body + source_size + xml_size + 1;
  }
  return orders;
}

}  // namespace mission_planner
