#pragma once
// Halls from maps/generate.py for the generated-hall suite (test) and bench: written into a scratch
// directory by the generator itself (Python 3, standard library), then checked like any map.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "warehousim/hall_check.h"

#ifndef WAREHOUSIM_MAPS
#define WAREHOUSIM_MAPS "maps"
#endif

namespace warehousim
{
namespace testing
{
/// The supervisors every hall is run with; a new one joins by its name here.
inline const std::vector<std::string>& hallSupervisors()
{
  static const std::vector<std::string> names{"tpg", "banker", "modified_banker", "lookahead"};
  return names;
}

/// A scratch directory of this process, removed with the object.
class ScratchDir
{
public:
  explicit ScratchDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid())))
  {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

/// Writes the hall of seed into dir (hall.mif, hall.mid, orders/); with pallet, its trucks and loading stations have
/// room to turn a 1.2 x 0.8 m pallet. @throws std::runtime_error if the generator fails
inline void generateHall(int seed, const std::filesystem::path& dir, bool pallet = false)
{
  const std::string command = "/usr/bin/python3 " WAREHOUSIM_MAPS "/generate.py --seed " + std::to_string(seed) +
                              (pallet ? " --pallet" : "") + " --out '" + dir.string() + "' > /dev/null";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("maps/generate.py --seed " + std::to_string(seed) + " failed");
}

}  // namespace testing
}  // namespace warehousim
