#include "warehouse_params/flat_yaml.h"

#include <fstream>
#include <regex>

namespace warehouse_params
{
std::vector<ParamLine> readParamsFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path + ": cannot be read");
  std::vector<ParamLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number)
  {
    text = text.substr(0, text.find('#'));
    if (text.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const std::size_t colon = text.find(':');
    const auto trim = [](std::string t)
    {
      t.erase(0, t.find_first_not_of(" \t"));
      t.erase(t.find_last_not_of(" \t\r") + 1);
      return t;
    };
    ParamLine line{number, trim(text.substr(0, colon == std::string::npos ? 0 : colon)),
                   colon == std::string::npos ? "" : trim(text.substr(colon + 1))};
    if (colon == std::string::npos || line.name.empty())
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": not `name: value`");
    if (line.value.size() >= 2 && line.value.front() == '"' && line.value.back() == '"')
      line.value = line.value.substr(1, line.value.size() - 2);
    lines.push_back(line);
  }
  return lines;
}

bool yamlNumber(const std::string& text)
{
  // YAML 1.1's int and float (PyYAML's resolver), without the base-60 and binary forms nobody writes here.
  static const std::regex number(
    R"([-+]?(0|[1-9][0-9_]*)|[-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+][0-9]+)?|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  return std::regex_match(text, number);
}

std::optional<double> wholeNumber(const std::string& text)
{
  std::size_t used = 0;
  double value = 0.0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    return std::nullopt;
  }
  if (used == 0 || used != text.size())
    return std::nullopt;
  return value;
}

}  // namespace warehouse_params
