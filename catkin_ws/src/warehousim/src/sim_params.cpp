#include "warehousim/sim_params.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <type_traits>

namespace warehousim
{
namespace
{
// Written as !(value > 0) so that NaN fails too; infinity is no speed or duration either.
bool positive(double value)
{
  return value > 0.0 && std::isfinite(value);
}

bool nonNegative(double value)
{
  return value >= 0.0 && std::isfinite(value);
}

}  // namespace

warehouse_model::TimingModel SimParams::timing() const
{
  return {speed, yaw_rate, lift_up_s, lift_down_s, production_delay_s};
}

std::string SimParams::validate() const
{
  const std::string timing_problem = timing().validate();
  if (!timing_problem.empty())
    return timing_problem;
  if (!positive(deadlock_timeout_s))
    return "deadlock_timeout_s: must be a positive finite number";
  if (!(step_s >= 1e-6 && step_s <= 0.5))  // the clock counts nanoseconds
    return "step_s: must be in [1e-6, 0.5]";
  if (!positive(vehicle_length))
    return "vehicle_length: must be a positive finite number";
  if (!positive(vehicle_width))
    return "vehicle_width: must be a positive finite number";
  if (!nonNegative(load_length))
    return "load_length: must be a finite number >= 0 (0: no load beyond the vehicle)";
  if (!nonNegative(load_width))
    return "load_width: must be a finite number >= 0 (0: no load beyond the vehicle)";
  if (!nonNegative(following_gap))
    return "following_gap: must be a finite number >= 0";
  if (!positive(turn_threshold))
    return "turn_threshold: must be a positive finite number";
  if (!nonNegative(accel))
    return "accel: must be a finite number >= 0 (0: full speed at once)";
  if (!nonNegative(yaw_accel))
    return "yaw_accel: must be a finite number >= 0 (0: full turn rate at once)";
  if (!nonNegative(bend_angle) || bend_angle > turn_threshold)
    return "bend_angle: must be a finite number in [0, turn_threshold]";
  if (!nonNegative(bend_speed) || bend_speed > speed)
    return "bend_speed: must be a finite number in [0, speed] (0: no slowing)";
  if (!positive(approach_speed) || approach_speed > speed)
    return "approach_speed: must be a positive finite number up to speed";
  return "";
}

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

void setParam(SimParams& params, const std::string& name, const std::string& value)
{
  bool found = false;
  visitFields(
    params,
    [&](const char* field_name, auto& field)
    {
      if (name != field_name)
        return;
      found = true;
      using Field = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<Field, std::string>)
        field = value;
      else
      {
        const std::optional<double> number = wholeNumber(value);
        if (!number || (std::is_integral_v<Field> && !(std::fabs(*number) < 2e9 && *number == std::trunc(*number))))
          throw std::invalid_argument(name + ": \"" + value + "\" is not " +
                                      (std::is_integral_v<Field> ? "a whole number" : "a number"));
        field = static_cast<Field>(*number);
      }
    });
  if (!found)
    throw std::invalid_argument(name + ": no such parameter");
}

void loadParamsFile(const std::string& path, SimParams& params)
{
  for (const ParamLine& line : readParamsFile(path))
  {
    try
    {
      setParam(params, line.name, line.value);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(path + ":" + std::to_string(line.line) + ": " + e.what());
    }
  }
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument(path + ": " + invalid);
}

}  // namespace warehousim
