#pragma once
/// A node handle's parameters as StrictReader's source, and the one call a node's loader makes.
#include <ros/ros.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "warehouse_params/strict_reader.h"

namespace warehouse_params
{
class RosSource
{
public:
  explicit RosSource(const ros::NodeHandle& nh) : nh_(nh) {}
  bool has(const std::string& name) const { return nh_.hasParam(name); }
  template <typename T>
  bool get(const std::string& name, T& value) const
  {
    return nh_.getParam(name, value);
  }
  std::string fullName(const std::string& name) const { return nh_.resolveName(name); }
  std::vector<std::string> keys() const
  {
    std::vector<std::string> names, keys;
    ros::param::getParamNames(names);
    const std::string prefix = nh_.getNamespace() + "/";
    for (const std::string& name : names)
      if (name.compare(0, prefix.size(), prefix) == 0)
      {
        const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
        if (std::find(keys.begin(), keys.end(), key) == keys.end())
          keys.push_back(key);
      }
    return keys;
  }

private:
  const ros::NodeHandle& nh_;
};

/// Reads params's fields (its visitFields) from the node's private parameters, strictly; also: keys the node reads
/// or sets by hand, not through the struct.
/// @throws std::invalid_argument "<full name>: what is wrong"
template <typename Params>
void readStrictly(const ros::NodeHandle& private_nh, Params& params, std::initializer_list<const char*> also)
{
  const RosSource source(private_nh);
  StrictReader<RosSource> reader(source);
  visitFields(params, reader);
  reader.also(also);
  const std::string problem = reader.problem();
  if (!problem.empty())
    throw std::invalid_argument(problem);
}

}  // namespace warehouse_params
