#include "map_processing/graph_params.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace map_processing
{
namespace
{
std::string number(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

// The checks are written as "!(value > 0)" rather than "value <= 0" so that NaN fails them too.
std::string mustBePositive(const char* field, double value, const char* unit = "metres")
{
  if (!(value > 0.0) || !std::isfinite(value))
    return std::string(field) + ": must be a positive finite number of " + unit + " (got " + number(value) + ")";
  return "";
}

std::string mustBeNonNegative(const char* field, double value, const char* unit = "metres")
{
  if (!(value >= 0.0) || !std::isfinite(value))
    return std::string(field) + ": must be a non-negative finite number of " + unit + " (got " + number(value) + ")";
  return "";
}

}  // namespace

std::string GraphParams::footprintName() const
{
  if (!loadWiderThanVehicle())
    return "the vehicle";
  return "the vehicle with its " + number(load_length) + " x " + number(load_width) + " m load";
}

std::string VehicleMotion::validate() const
{
  for (const std::string& check :
       {mustBePositive("vehicle_speed", speed, "m/s"), mustBePositive("vehicle_yaw_rate", yaw_rate, "rad/s"),
        mustBeNonNegative("vehicle_turn_threshold", turn_threshold, "radians"),
        mustBeNonNegative("lift_up_s", lift_up_s, "seconds"), mustBeNonNegative("lift_down_s", lift_down_s, "seconds")})
    if (!check.empty())
      return check;
  if (turn_threshold >= M_PI)
    return "vehicle_turn_threshold: must be below pi (a vehicle turns in place for a sharper bend)";
  return "";
}

std::string VehicleMotion::differences(const VehicleMotion& other) const
{
  std::string out;
  const std::pair<const char*, std::pair<double, double>> fields[] = {
    {"vehicle_speed", {speed, other.speed}},
    {"vehicle_yaw_rate", {yaw_rate, other.yaw_rate}},
    {"vehicle_turn_threshold", {turn_threshold, other.turn_threshold}},
    {"lift_up_s", {lift_up_s, other.lift_up_s}},
    {"lift_down_s", {lift_down_s, other.lift_down_s}},
  };
  for (const auto& [name, values] : fields)
    if (!(std::abs(values.first - values.second) <= 1e-6))
      out += (out.empty() ? "" : ", ") + std::string(name) + " " + number(values.first) + " against " +
             number(values.second);
  return out;
}

std::string GraphParams::validate() const
{
  const std::string motion_error = motion.validate();
  if (!motion_error.empty())
    return motion_error;
  const std::string checks[] = {
    mustBePositive("vehicle_length", vehicle_length),
    mustBePositive("vehicle_width", vehicle_width),
    mustBeNonNegative("load_length", load_length),
    mustBeNonNegative("load_width", load_width),
    mustBeNonNegative("safety_margin", safety_margin),
    mustBePositive("resolution", resolution),
    mustBeNonNegative("vehicle_gap", vehicle_gap),
    mustBeNonNegative("min_spur_length", min_spur_length),
    mustBeNonNegative("simplify_tolerance", simplify_tolerance),
    mustBeNonNegative("two_lane_min_width", two_lane_min_width),
    mustBePositive("open_area_clearance", open_area_clearance),
    mustBePositive("roadmap_pitch", roadmap_pitch),
    mustBeNonNegative("node_merge_distance", node_merge_distance),
    mustBeNonNegative("attach_snap_distance", attach_snap_distance),
    mustBeNonNegative("station_on_lane_distance", station_on_lane_distance),
    mustBeNonNegative("lane_snap_tolerance", lane_snap_tolerance),
  };
  for (const std::string& problem : checks)
    if (!problem.empty())
      return problem;

  // A coarser grid cannot represent the clearance band around obstacles: the skeleton would
  // run through gaps the vehicle does not fit in, or vanish from aisles it does fit in.
  if (resolution > 0.5 * clearance())
    return "resolution: " + number(resolution) + " m is coarser than half the clearance (" + number(0.5 * clearance()) +
           " m = (footprint width / 2 + safety_margin) / 2)";
  // Deviation beyond the clearance would let simplified lanes leave the skeleton's corridor
  // entirely; the clearance check would then split nearly every segment again.
  if (simplify_tolerance > clearance())
    return "simplify_tolerance: " + number(simplify_tolerance) + " m exceeds the clearance (" + number(clearance()) +
           " m)";
  // Closer lanes would let vehicles passing side by side touch, or come closer than the margin.
  if (two_lane_min_width > 0.0 && laneSeparation() < footprintWidth() + safety_margin)
    return "two_lane_min_width: " + number(two_lane_min_width) + " m leaves lanes " + number(laneSeparation()) +
           " m apart, closer than the footprint's width + safety_margin (" + number(footprintWidth() + safety_margin) +
           "); it must be at least " + number(footprintWidth() + safety_margin + 2.0 * twoLaneWallClearance()) +
           " m, or 0 (derived)";
  // Closer lattice nodes would be one resource with their neighbours (their footprints overlap when turning).
  // Only where it is used: a load that needs a wider pitch must not stop halls without open-area roadmaps.
  if (open_area_roadmaps && roadmap_pitch < 2.0 * defaultLaneSeparation())
    return "roadmap_pitch: " + number(roadmap_pitch) + " m is less than twice a vehicle's turning clearance (" +
           number(2.0 * defaultLaneSeparation()) + " m, with its load)";
  if (open_area_clearance < clearance())
    return "open_area_clearance: " + number(open_area_clearance) + " m is less than the clearance (" +
           number(clearance()) + " m)";
  if (station_on_lane_distance > attachSnapDistance())
    return "station_on_lane_distance: " + number(station_on_lane_distance) +
           " m must not exceed the attach snap distance (" + number(attachSnapDistance()) + " m)";
  if (max_grid_cells < 16)
    return "max_grid_cells: must be at least 16 (got " + std::to_string(max_grid_cells) + ")";
  return "";
}

}  // namespace map_processing
