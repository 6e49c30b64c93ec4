#pragma once
/// The vehicle dimensions and distances the physical resource model is built for.
#include "map_processing/lane_graph.h"

namespace task_scheduler
{
/// Vehicle dimensions for conflict zones and stopping places.
struct ArcSpacing
{
  /// The footprint the graph's lanes were built for: the larger of vehicle and load, as the lanes keep clear.
  /// Resources are fixed while vehicles change between empty and loaded, and an empty vehicle's resource borders
  /// on a loaded one's wherever the work takes them, so the empty footprint would only help where two empty
  /// vehicles meet.
  static ArcSpacing of(const map_processing::VehicleFootprint& footprint)
  {
    ArcSpacing spacing;
    spacing.vehicle_length = footprint.length();
    spacing.vehicle_width = footprint.width();
    return spacing;
  }

  double vehicle_length = map_processing::kTableIVehicleLength;
  double vehicle_width = map_processing::kTableIVehicleWidth;
  /// Kept between vehicles queued one behind the other on an arc (the simulators' bumper keeps 0.3 m).
  double gap = 0.3;
  /// Kept between the footprints of vehicles on different resources, whatever they do there: stand, turn in
  /// place, drive. The lane builder's safety margin keeps the same from walls.
  double clearance = 0.1;
  /// Added to the clearance where either vehicle drives: how far a controller may stray from its lane, in a bend
  /// most (agv_controller's FollowerTest bounds it at 0.07 m beyond the floor reserved for a bend). Vehicles standing
  /// or turning in place at nodes are placed to a few centimetres and keep the clearance alone. With 0.1 m in all,
  /// two vehicles in ODE S1 touched: one stopped at arc 27's hold before node 19 (0.098 m from the other's nominal
  /// path) while the other drove the lane change out of node 19.
  double tracking = 0.05;
  /// Centre distance at which two vehicles are clear of each other whatever their headings.
  double separation() const;
  /// Centre distance between vehicles queued one behind the other on an arc.
  double spacing() const { return vehicle_length + gap; }
};

}  // namespace task_scheduler
