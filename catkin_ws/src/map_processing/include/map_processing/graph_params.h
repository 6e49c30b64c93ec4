#pragma once
/// Parameters of lane-graph generation, with defaults (Table I vehicle).
#include <cmath>
#include <cstddef>
#include <string>

#include "map_processing/lane_graph.h"

namespace map_processing
{
struct GraphParams
{
  double vehicle_length = kTableIVehicleLength;  ///< m
  double vehicle_width = kTableIVehicleWidth;    ///< m
  /// The load, centred on the vehicle with its length along the vehicle's (a EUR pallet: 1.2 x 0.8); 0 = none.
  /// Lanes keep the larger of vehicle and load clear (footprint()).
  double load_length = 0.0;
  double load_width = 0.0;
  /// How the vehicles move: not used to build the lanes, carried with them to every module that plans (fleet.h).
  VehicleMotion motion;
  double safety_margin = 0.10;       ///< m, added to the half-width when growing obstacles
  double resolution = 0.05;          ///< m per cell of the clearance grid
  double vehicle_gap = 0.5;          ///< m between queued vehicles, for arc capacity
  double min_spur_length = 1.0;      ///< m; dead-end skeleton branches shorter than this are pruned
  double simplify_tolerance = 0.05;  ///< m, Douglas-Peucker tolerance for arc polylines
  /// Generated lanes: aisles wide enough get two one-way lanes (two_lane_aisles.h). false keeps one
  /// two-way lane per aisle, as the paper's system had.
  bool two_lane_aisles = true;
  /// m of free aisle width from which two one-way lanes are made; 0 = derived from the vehicle:
  /// 2 * footprintWidth() + 6 * safety_margin (twoLaneMinWidth()).
  double two_lane_min_width = 0.0;
  /// Generated lanes: open areas get a lattice of lanes (open_area_roadmap.h) instead of the skeleton's ring.
  /// Off by default: the lattice takes an open area from the skeleton but leaves out its edges (door recesses,
  /// pillars, a corridor's mouth), where stations then find no lane (see the README's known limits).
  bool open_area_roadmaps = false;
  /// m: a cell is in an open area when it lies within this of a cell this far from every wall and
  /// obstacle (free space at least twice as wide, a few vehicles across).
  double open_area_clearance = 2.5;
  double roadmap_pitch = 3.0;  ///< m between the lattice's lanes in open areas

  // Added for lane generation (lane_builder.cpp); the defaults suit the Table I vehicle.
  double node_merge_distance = 0.0;  ///< m; junctions closer than this become one node; 0 = footprintLength()
  /// m; a station's approach arc ends at an existing node this close to its attachment point rather than
  /// splitting the lane there (a split closer than that would make a near-duplicate node); 0 = mergeDistance()
  double attach_snap_distance = 0.0;
  /// m; a station this close to a lane is put on the lane itself instead of getting a (degenerate) approach arc
  double station_on_lane_distance = 0.1;
  double lane_snap_tolerance = 0.1;  ///< m; explicit lanes' endpoints and crossings this close are one node
  bool prune_dead_ends = true;       ///< generated lanes: drop dead ends and components that lead to no station
  /// Largest clearance grid; beyond it the resolution is coarsened (with a warning), as long as it stays valid.
  std::size_t max_grid_cells = 16000000;

  VehicleFootprint footprint() const { return {vehicle_length, vehicle_width, load_length, load_width}; }
  /// The larger of vehicle and load: what every derived distance below is made for.
  double footprintLength() const { return footprint().length(); }
  double footprintWidth() const { return footprint().width(); }
  /// Whether the load reaches beyond the vehicle (and so the lanes keep more clear than the vehicle needs).
  bool loadWiderThanVehicle() const { return footprintLength() > vehicle_length || footprintWidth() > vehicle_width; }
  /// "the vehicle", or "the vehicle with its 1.2 x 0.8 m load", for error messages.
  std::string footprintName() const;

  /// Distance below which junctions are merged.
  double mergeDistance() const { return node_merge_distance > 0.0 ? node_merge_distance : footprintLength(); }
  /// Distance within which a station's approach reuses a node.
  double attachSnapDistance() const { return attach_snap_distance > 0.0 ? attach_snap_distance : mergeDistance(); }

  /// Clearance every lane point keeps from walls and obstacles.
  double clearance() const { return 0.5 * footprintWidth() + safety_margin; }
  /// Centre distance wide aisles' two lanes get where there is room: two vehicles side by side may
  /// both turn in place (each sweeps a circle of its half-diagonal) and keep the safety margin apart.
  double defaultLaneSeparation() const { return std::hypot(footprintLength(), footprintWidth()) + safety_margin; }
  /// What a wide aisle's lanes keep from walls and obstacles: the clearance and the margin once more. A
  /// vehicle following a lane that swerves off the centre line strays farther from it than one on a straight
  /// line (the ODE vehicles touched a 1.85 m corridor's wall with the plain clearance).
  double twoLaneWallClearance() const { return clearance() + safety_margin; }
  /// Free width from which an aisle gets two one-way lanes: by default, room for two vehicles side
  /// by side, with two safety margins from each wall and one on each side of each vehicle between them.
  double twoLaneMinWidth() const
  {
    return two_lane_min_width > 0.0 ? two_lane_min_width : 2.0 * footprintWidth() + 6.0 * safety_margin;
  }
  /// The least centre distance of a wide aisle's two lanes: each keeps twoLaneWallClearance() from the sides.
  double laneSeparation() const { return twoLaneMinWidth() - 2.0 * twoLaneWallClearance(); }
  /// The paper's lane network, as the skeleton gives it: one two-way lane per aisle however wide, open
  /// areas as the skeleton's ring (map_tool, warehousim and resource_tool --single-lane).
  void useSingleLanes()
  {
    two_lane_aisles = false;
    open_area_roadmaps = false;
  }
  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace map_processing
