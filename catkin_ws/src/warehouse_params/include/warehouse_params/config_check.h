#pragma once
/// The checks every package's params test makes: its config yaml and its params struct agree (every field
/// in the yaml with its default, nothing else), so that the two cannot drift apart; and validate() refuses each
/// invalid value by the name of its field. ROS-free.
#include <map>
#include <string>
#include <vector>

#include "warehouse_params/flat_yaml.h"

namespace warehouse_params
{
/// What differs between the yaml at path and defaults (its visitFields), one line each; empty if they agree.
/// extra: keys the yaml may set beyond the struct's fields (a node's own settings, read by hand).
template <typename Params>
std::vector<std::string> configMismatches(const std::string& path, const Params& defaults,
                                          const std::vector<std::string>& extra = {})
{
  std::map<std::string, ParamLine> config;
  std::vector<std::string> out;
  for (const ParamLine& line : readParamsFile(path))
    config[line.name] = line;
  visitFields(defaults,
              [&](const char* name, const auto& field)
              {
                const auto found = config.find(name);
                if (found == config.end())
                {
                  out.push_back(std::string(name) + " is a field but not in " + path);
                  return;
                }
                using Field = std::decay_t<decltype(field)>;
                Field from_file = field;
                if constexpr (std::is_arithmetic_v<Field> && !std::is_same_v<Field, bool>)
                  if (!yamlNumber(found->second.value))
                  {
                    out.push_back(path + ":" + std::to_string(found->second.line) + ": " + name + ": \"" +
                                  found->second.value + "\" is a string to rosparam (YAML 1.1), not a number");
                    config.erase(found);
                    return;
                  }
                try
                {
                  setFromText(name, found->second.value, from_file);
                  if (!(from_file == field))
                    out.push_back(path + ":" + std::to_string(found->second.line) + ": " + name + " is \"" +
                                  found->second.value + "\", its default is another");
                }
                catch (const std::invalid_argument& e)
                {
                  out.push_back(path + ":" + std::to_string(found->second.line) + ": " + e.what());
                }
                config.erase(found);
              });
  for (const std::string& key : extra)
    config.erase(key);
  for (const auto& [name, line] : config)
    out.push_back(path + ":" + std::to_string(line.line) + ": " + name + " is set, but no field reads it");
  return out;
}

/// "" if params, changed by change(params), fail validate() with an error that names field first ("field: ...");
/// else what validate() said instead.
template <typename Params, typename Change>
std::string refusalMismatch(Params params, Change change, const std::string& field)
{
  change(params);
  const std::string error = params.validate();
  return error.rfind(field + ":", 0) == 0 ? "" : "expected an error naming " + field + ", got '" + error + "'";
}

}  // namespace warehouse_params
