#pragma once
/// Reading a params struct strictly. Every params struct lists its fields once, in a visitFields(p, visit)
/// next to it (visit(name, field) per field, the names of its config yaml); the node's loader, the yaml
/// test (config_check.h) and any other reader go through that one list. StrictReader is the visit: a
/// value of the wrong type, or a key under the node's namespace that no field reads, is an error naming
/// the full parameter name. ROS-free: the source is a template (ros_source.h for a node handle).
#include <algorithm>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "warehouse_params/fields.h"

namespace warehouse_params
{
/// What a field expects, for the error.
template <typename T>
const char* typeName()
{
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_same_v<T, std::string>)
    return "a string";
  else if constexpr (std::is_integral_v<T>)
    return std::is_unsigned_v<T> ? "a whole number >= 0" : "a whole number";
  else
    return "a number";
}

/// Source: bool has(name); bool get(name, bool|int|double|std::string&) (false on a wrong type; an int is a
/// number too); std::string fullName(name); std::vector<std::string> keys() (the first component of every
/// parameter under the namespace).
template <typename Source>
class StrictReader
{
public:
  explicit StrictReader(const Source& source) : source_(source) {}

  template <typename T>
  void operator()(const char* name, T& field)
  {
    known_.insert(name);
    if (!problem_.empty() || !source_.has(name))
      return;
    bool ok = false;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, int>)
    {
      int value = 0;
      ok = source_.get(name, value) && (!std::is_unsigned_v<T> || value >= 0);
      if (ok)
        field = static_cast<T>(value);
    }
    else
      ok = source_.get(name, field);
    if (!ok)
      problem_ = source_.fullName(name) + ": must be " + typeName<T>();
  }

  /// Keys the node reads by hand (not through a struct's fields).
  void also(std::initializer_list<const char*> names) { known_.insert(names.begin(), names.end()); }

  /// "" if every value had its field's type and every key under the namespace is known; else the first problem,
  /// "<full name>: what is wrong".
  std::string problem() const
  {
    if (!problem_.empty())
      return problem_;
    for (const std::string& key : source_.keys())
      if (!known_.count(key))
      {
        std::string names;
        for (const std::string& k : known_)
          names += (names.empty() ? "" : ", ") + k;
        return source_.fullName(key) + ": no such parameter (misspelt, or set for another node?); known: " + names;
      }
    return "";
  }

private:
  const Source& source_;
  std::set<std::string> known_;
  std::string problem_;
};

}  // namespace warehouse_params
