#pragma once
/// Each truck's loading order, as its order file gives it: the loading groups one after another (the
/// last stop's first), the pallets of one group in any order. The independent checks of both the
/// discrete simulator's monitor and warehouse_status use it.
#include <mission_planner/mission.h>

#include <map>
#include <string>
#include <vector>

namespace warehouse_model
{
class LoadingOrder
{
public:
  /// orders: what the trucks ordered (read from the order files, not from a planner's output). in_order false: the
  /// trucks take their pallets in any order (mission_planner's unordered release, MAPD tasks), only what they did
  /// not order is refused.
  explicit LoadingOrder(const mission_planner::MissionPlan& orders, bool in_order = true);

  /// orders has grown (truck orders accepted while running, mission_planner::appendMissions): the loading groups
  /// it has beyond those known are expected after them.
  void extend(const mission_planner::MissionPlan& orders);

  enum class Verdict
  {
    Taken,       ///< the pallet was next, and is counted as loaded
    NotOrdered,  ///< the truck ordered nothing (or is not a truck of the order)
    OutOfOrder   ///< the truck's open group holds no pallet of this type
  };

  /// A pallet of this type reached the truck.
  Verdict deliver(const std::string& truck, const std::string& pallet_type);
  /// The mission was given up (reported undeliverable): its pallet is no longer expected, and counts as loaded
  /// for the order of its truck's groups. A mission given up twice, or not of the orders, changes nothing.
  void giveUp(mission_planner::MissionId mission);

  struct Missing
  {
    std::string truck, pallet_type;
    int count = 0;
  };
  /// The pallets still expected, by truck, then loading group in order, then type.
  std::vector<Missing> missing() const;

private:
  /// Per truck, per loading group (in order; finished ones empty), the pallets of each type still expected.
  std::map<std::string, std::vector<std::map<std::string, int>>> expected_;
  std::map<mission_planner::MissionId, std::pair<std::string, std::size_t>> group_of_;  ///< truck, group index
  std::map<mission_planner::MissionId, std::string> type_of_;
  bool in_order_ = true;
};

/// The words for a verdict other than Taken, as the monitors report it: "ordered nothing but got a B",
/// "got a B from agv_2 out of its loading order".
std::string describe(LoadingOrder::Verdict verdict, const std::string& truck, const std::string& pallet_type,
                     std::size_t vehicle);

}  // namespace warehouse_model
