#pragma once
/// Flat parameter files (every package's config/default.yaml, warehousim's calibrated profiles): one
/// `name: value  # comment` per line. ROS-free.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace warehouse_params
{
/// One `name: value  # comment` line, with its line number.
struct ParamLine
{
  int line = 0;
  std::string name, value;  ///< value without quotes or comment
};

/// The settings of a flat parameter file, in order. @throws std::invalid_argument "FILE:LINE: ..." if it cannot be
/// read or a line is not `name: value`.
std::vector<ParamLine> readParamsFile(const std::string& path);

/// The whole of text as a number (std::stod's syntax, so "inf" and "nan" too), nullopt if it is not one.
std::optional<double> wholeNumber(const std::string& text);

/// Whether rosparam (YAML 1.1) reads text as a number: "1e8" and "1.0e8" it reads as strings, so that a number
/// parameter written so silently keeps its default (it wants "1.0e+8").
bool yamlNumber(const std::string& text);

/// The text of a field's value as the yaml writes it: "true"/"false", a string as it is, a number as parsed.
/// Sets field from it. @throws std::invalid_argument "<name>: \"<text>\" is not a number" (or whole number, or
/// true or false).
template <typename Field>
void setFromText(const std::string& name, const std::string& text, Field& field)
{
  if constexpr (std::is_same_v<Field, std::string>)
    field = text;
  else if constexpr (std::is_same_v<Field, bool>)
  {
    if (text != "true" && text != "false")
      throw std::invalid_argument(name + ": \"" + text + "\" is not true or false");
    field = text == "true";
  }
  else
  {
    const std::optional<double> number = wholeNumber(text);
    const bool whole = number && std::fabs(*number) < 2e9 && *number == std::trunc(*number);
    if (!number || (std::is_integral_v<Field> && (!whole || (std::is_unsigned_v<Field> && *number < 0))))
      throw std::invalid_argument(name + ": \"" + text + "\" is not " +
                                  (std::is_integral_v<Field> ? "a whole number" : "a number"));
    field = static_cast<Field>(*number);
  }
}

/// Sets the field of params (its visitFields) called name from its text.
/// @throws std::invalid_argument naming the field: no such field, or text not of its type. Validates nothing else.
template <typename Params>
void setField(Params& params, const std::string& name, const std::string& text)
{
  bool found = false;
  visitFields(params,
              [&](const char* field_name, auto& field)
              {
                if (name == field_name)
                {
                  found = true;
                  setFromText(name, text, field);
                }
              });
  if (!found)
    throw std::invalid_argument(name + ": no such parameter");
}

}  // namespace warehouse_params
